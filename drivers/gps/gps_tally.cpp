#include "drivers/gps/gps_tally.h"

#include <cstdio>

#include "drivers/byte_order.h"
#include "drivers/gps/novatel_parse.h"
#include "drivers/gps/ubx_parse.h"

namespace navd::drv::gps {
namespace {

// The formatter of "$ttFFF," or the name of a proprietary "$PXXX,", at most 7 characters.
std::uint64_t nmea_key(const Packet& p) {
  const std::size_t from = p.size > 1 && p.data[1] == 'P' ? 1 : 3;
  std::uint64_t k = 0;
  for (std::size_t i = from; i < p.size && i < from + 7; ++i) {
    const std::uint8_t c = p.data[i];
    if (c == ',' || c == '*') break;
    k = k << 8 | c;
  }
  return k;
}

std::uint64_t key_of(const Packet& p) {
  switch (p.type) {
    case PacketType::Nmea: return nmea_key(p);
    case PacketType::Ubx: return static_cast<std::uint64_t>(p.data[2]) << 8 | p.data[3];
    case PacketType::Novatel: return get_le<std::uint16_t>(p.data + 4);
  }
  return 0;
}

const char* ubx_name(std::uint64_t key) {
  switch (key) {
    case kUbxClassNav << 8 | kUbxNavPvt: return "NAV-PVT";
    case kUbxClassNav << 8 | kUbxNavSol: return "NAV-SOL";
    case kUbxClassNav << 8 | kUbxNavPosllh: return "NAV-POSLLH";
    case kUbxClassNav << 8 | kUbxNavTimegps: return "NAV-TIMEGPS";
    case kUbxClassNav << 8 | kUbxNavTimeutc: return "NAV-TIMEUTC";
    case kUbxClassHnr << 8 | kUbxHnrPvt: return "HNR-PVT";
    default: return nullptr;
  }
}

}  // namespace

void PacketTally::count(const Packet& p, bool used) {
  const std::uint64_t key = key_of(p);
  std::size_t i = 0;
  while (i < n_ && (entries_[i].key != key || entries_[i].type != p.type)) ++i;
  if (i == n_) {
    if (n_ == kMaxTypes) {
      ++other_;
      return;
    }
    entries_[n_++] = TallyEntry{p.type, key, 0, 0};
  }
  ++(used ? entries_[i].used : entries_[i].not_used);
}

std::string PacketTally::name(const TallyEntry& e) {
  char b[24];
  switch (e.type) {
    case PacketType::Nmea: {
      std::string s;
      for (int shift = 56; shift >= 0; shift -= 8) {
        const char c = static_cast<char>(e.key >> shift & 0xFF);
        if (c != 0) s += c;
      }
      return s;
    }
    case PacketType::Ubx:
      if (const char* n = ubx_name(e.key)) return n;
      std::snprintf(b, sizeof b, "UBX %02X-%02X", static_cast<unsigned>(e.key >> 8),
                    static_cast<unsigned>(e.key & 0xFF));
      return b;
    case PacketType::Novatel:
      if (e.key == kNovatelBestxyzId) return "BESTXYZB";
      std::snprintf(b, sizeof b, "NovAtel %u", static_cast<unsigned>(e.key));
      return b;
  }
  return "?";
}

}  // namespace navd::drv::gps
