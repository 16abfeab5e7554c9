// The epoch assembler: parsed NMEA sentences and UBX/NovAtel messages in,
// whole navigation epochs (gps_epoch.h) out, on the GPS time scale
// (docs/gps.md, "Epochs").
//
// - NMEA: sentences of one epoch share a UTC time of day (GGA, GNS, GLL, RMC,
//   GST, ZDA; VTG and GSA have none); CycleTracker (gps_cycle.h) decides when
//   an epoch is complete. The date comes from RMC or ZDA (also from one that
//   comes after its epoch was handed on) and is carried to later epochs while
//   time runs forward by less than 12 h (rolling over at midnight); epochs
//   without a date are held (up to kMaxHeld) and dated when the next date
//   arrives. Ellipsoidal height = altitude + geoid separation, unknown when
//   the separation is empty. NMEA has no vertical velocity.
// - UBX: the messages of one iTOW (NAV-PVT, HNR-PVT, NAV-SOL, NAV-POSLLH,
//   NAV-TIMEGPS, NAV-TIMEUTC) make one epoch through a CycleTracker; NovAtel
//   BESTXYZB is a whole epoch.
// - Leap seconds: from NAV-TIMEGPS, or the UTC time of NAV-PVT, HNR-PVT or
//   NAV-TIMEUTC when the receiver says it is fully resolved, else the
//   configured value; NMEA times are converted with the latest one. A
//   second 60 in NMEA (UTC 23:59:60) is a leap second being inserted: GPS
//   time runs on through it, and from the next UTC day GPS - UTC is one
//   more. NMEA cannot say that a leap second was removed (23:59:58 followed
//   by 00:00:00; none ever was): the GPS time would then run 1 s fast until
//   a receiver's leap count corrects it.
// - Auto mode: while binary navigation messages come, NMEA epochs are not
//   handed on (a u-blox printing both would give every epoch twice): those
//   up to 1.5 binary steps after the last binary message; later ones are
//   (the receiver switched to NMEA). When binary messages begin, the open
//   NMEA epoch is handed on unless it is the same instant.
#pragma once

#include <cstdint>
#include <vector>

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
  std::uint64_t no_time = 0;      // dropped: no date (NMEA) or week (UBX) known in time
  std::uint64_t no_position = 0;  // dropped: no position in the epoch's messages
  std::uint64_t late = 0;         // messages after their epoch was handed on (dates still used)
  std::uint64_t nmea_ignored = 0; // NMEA epochs beside binary navigation messages (auto mode)
  std::uint64_t held = 0;         // NMEA epochs held for a date, then handed on
  std::uint64_t leap_changes = 0; // GPS - UTC changed after the receiver first gave it (a leap second)
};

class EpochAssembler {
 public:
  static constexpr std::size_t kMaxHeld = 64;

  /// nmea_beside_binary: keep making NMEA epochs when binary ones are seen.
  EpochAssembler(int leap_s, bool nmea_beside_binary);

  void add(const NmeaSentence& s, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavPvt& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxHnrPvt& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavSol& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavPosllh& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavTimegps& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const UbxNavTimeutc& m, std::int64_t t_rx_ns, EpochSink& out);
  void add(const NovatelBestxyz& m, std::int64_t t_rx_ns, EpochSink& out);
  /// End of input: hands on the open epochs (held ones without a date are dropped).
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
  struct Held {
    GpsEpoch e;
    std::int64_t tod_ms = 0;
  };
  // Which UBX message gave a field group: a better one overwrites it.
  enum class UbxSource : std::uint8_t { None, Sol, Posllh, Hnr, Pvt };
  struct UbxOpen {
    GpsEpoch e;
    std::uint32_t itow_ms = 0;
    bool has_itow = false, has_time = false;
    UbxSource position = UbxSource::None, velocity = UbxSource::None, fix = UbxSource::None;
  };

  // gps_assembler_nmea.cpp
  void merge_nmea(const NmeaSentence& s, std::int64_t t_rx_ns, NmeaOpen& o);
  void close_nmea(NmeaOpen& o, EpochSink& out);
  void nmea_date(std::int64_t day, std::int64_t tod_ms, EpochSink& out);
  bool carried_day(std::int64_t tod_ms, std::int64_t& day);
  void hold(const NmeaOpen& o);
  void hand_on_nmea(GpsEpoch e, std::int64_t day, std::int64_t tod_ms, EpochSink& out);
  // gps_assembler_ubx.cpp
  UbxOpen* ubx_begin(std::uint32_t itow_ms, int type, std::int64_t t_rx_ns, EpochSink& out);
  UbxOpen* ubx_begin_utc(std::uint32_t itow_ms, const UbxUtc& utc, int type,
                         std::int64_t t_rx_ns, EpochSink& out);
  void ubx_end(EpochSink& out, bool whole = false);
  void close_ubx(UbxOpen& o, EpochSink& out);
  void time_message(std::uint32_t itow_ms, int type, bool timed, std::int64_t gps_ns,
                    std::int64_t t_rx_ns, EpochSink& out);
  bool utc_week(std::uint32_t itow_ms, const UbxUtc& u, int& week);
  // gps_assembler.cpp
  void hand_on(const GpsEpoch& e, EpochSink& out);
  void binary_seen(std::int64_t tow_ms, EpochSink& out);
  bool beside_binary(std::int64_t tod_ms);
  bool week_for(std::uint32_t itow_ms, int& week) const;
  void note_time(std::int64_t gps_ns);
  void set_leap(int leap_s);

  int leap_s_;
  bool leap_from_receiver_ = false;  // leap_s_ is the receiver's, not the config's
  // After a UTC 23:59:60 in NMEA: the UTC day from which leap_s_ is one more.
  std::int64_t leap_day_ = INT64_MAX;
  bool nmea_beside_binary_, binary_seen_ = false;
  bool nmea_live_ = true;  // NMEA epochs are handed on (auto mode)
  // The UTC time of day of the last binary navigation message and the step
  // between its instants: NMEA epochs up to 1.5 steps after it are its copies.
  std::int64_t binary_tod_ms_ = 0, binary_step_ms_ = 1000;
  CycleTracker nmea_cycle_, ubx_cycle_;
  NmeaOpen nmea_, nmea_prev_;  // the open epoch and the previous one, still incomplete
  UbxOpen ubx_, ubx_prev_;
  std::vector<Held> held_;  // reserved at construction: never grows past kMaxHeld
  bool has_day_ = false;    // the last NMEA date and time of day, for epochs without a date
  std::int64_t last_day_ = 0, last_tod_ms_ = 0;
  bool has_gps_time_ = false;  // the last GPS time seen, for messages without a week
  std::int64_t last_gps_ns_ = 0;
  AssemblerCounters counters_;
};

}  // namespace navd::drv::gps
