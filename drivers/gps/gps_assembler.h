// The epoch assembler: parsed NMEA sentences and UBX/NovAtel messages in,
// whole navigation epochs (gps_epoch.h) out, on the GPS time scale.
//
// - NMEA: sentences of one epoch share a UTC time of day (GGA, RMC, GST, ZDA;
//   VTG and GSA have none); CycleTracker (gps_cycle.h) decides when an epoch
//   is complete. The date comes from RMC or ZDA and is carried over (with
//   midnight roll-over) to epochs without one; epochs before any date are
//   dropped (counted). Ellipsoidal height = GGA altitude + geoid separation.
//   NMEA has no vertical velocity: v_d_mps stays empty.
// - UBX NAV-PVT and NovAtel BESTXYZB are each a whole epoch. NAV-SOL and
//   NAV-POSLLH (older receivers) merge by iTOW through a CycleTracker.
// - Leap seconds: from NAV-PVT when its UTC time is fully resolved, else
//   the configured value; NMEA times are converted with the latest one.
// - In auto mode NMEA stops making epochs once binary navigation messages
//   are seen (a u-blox printing both would give every epoch twice).
#pragma once

#include <cstdint>

#include "drivers/gps/gps_cycle.h"
#include "drivers/gps/gps_epoch.h"
#include "drivers/gps/nmea_parse.h"
#include "drivers/gps/novatel_parse.h"
#include "drivers/gps/ubx_parse.h"

namespace navd::drv::gps {

class EpochSink {
 public:
  virtual ~EpochSink() = default;
  virtual void epoch(const GpsEpoch& e) = 0;
};

struct AssemblerCounters {
  std::uint64_t epochs = 0;
  std::uint64_t no_time = 0;      // dropped: no date (NMEA) or week (UBX) known yet
  std::uint64_t no_position = 0;  // dropped: no position in the epoch's messages
  std::uint64_t late = 0;         // messages after their epoch was handed on
  std::uint64_t nmea_ignored = 0; // NMEA beside binary navigation messages (auto mode)
};

class EpochAssembler {
 public:
  /// nmea_beside_binary: keep making NMEA epochs when binary ones are seen.
  EpochAssembler(int leap_s, bool nmea_beside_binary);

  void add(const NmeaSentence& s, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavPvt& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavSol& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavPosllh& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const NovatelBestxyz& m, std::int64_t t_rx_ns, EpochSink& out);
  /// End of input: hands on the open epochs.
  void flush(EpochSink& out);

  int leap_seconds() const { return leap_s_; }
  const AssemblerCounters& counters() const { return counters_; }

 private:
  struct NmeaOpen {
    GpsEpoch e;
    std::int64_t tod_ms = 0;
    bool has_tod = false, has_date = false, has_position = false, fix_from_gga = false;
    std::int64_t day = 0;
  };
  struct UbxOpen {
    GpsEpoch e;
    std::uint32_t itow_ms = 0;
    bool has_itow = false, has_time = false, has_position = false;
  };

  void close_nmea(EpochSink& out);
  void close_ubx(EpochSink& out);
  void hand_on(const GpsEpoch& e, EpochSink& out);
  void binary_seen();
  bool week_for(std::uint32_t itow_ms, int& week) const;
  void note_time(std::int64_t gps_ns);

  int leap_s_;
  bool nmea_beside_binary_, binary_seen_ = false;
  CycleTracker nmea_cycle_, ubx_cycle_;
  NmeaOpen nmea_;
  UbxOpen ubx_;
  bool has_day_ = false;  // the last NMEA date and time of day, for epochs without a date
  std::int64_t last_day_ = 0, last_tod_ms_ = 0;
  bool has_gps_time_ = false;  // the last GPS time seen, for messages without a week
  std::int64_t last_gps_ns_ = 0;
  AssemblerCounters counters_;
};

}  // namespace navd::drv::gps
