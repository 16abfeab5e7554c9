// Packets counted by type for `navtool decode`'s summary: NMEA by sentence
// formatter (GGA, any talker; proprietary ones by their name, PUBX), UBX by
// class and id, NovAtel by message id; each as used (fed an epoch) or not
// (a type not decoded, or malformed fields). A fixed table, no allocation:
// types beyond kMaxTypes are counted together as "other".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/gps/gps_lexer.h"

namespace navd::drv::gps {

struct TallyEntry {
  PacketType type = PacketType::Nmea;
  std::uint64_t key = 0;  // NMEA: the formatter's characters; UBX: class << 8 | id; NovAtel: id
  std::uint64_t used = 0, not_used = 0;
};

class PacketTally {
 public:
  static constexpr std::size_t kMaxTypes = 48;

  void count(const Packet& p, bool used);

  std::size_t size() const { return n_; }
  const TallyEntry& operator[](std::size_t i) const { return entries_[i]; }
  std::uint64_t other() const { return other_; }
  /// "GGA", "PUBX", "NAV-PVT", "UBX 02-15", "BESTXYZB", "NovAtel 42".
  static std::string name(const TallyEntry& e);

 private:
  TallyEntry entries_[kMaxTypes];
  std::size_t n_ = 0;
  std::uint64_t other_ = 0;
};

}  // namespace navd::drv::gps
