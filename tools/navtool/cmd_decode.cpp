// navtool decode: the navigation epochs of a raw receiver capture as JSON
// lines, like gpsd's gpsdecode (docs/gps.md); the lexer's counters on stderr.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "core/units.h"
#include "drivers/gps/gps_epoch_decoder.h"
#include "drivers/gps/gps_time.h"
#include "tools/navtool/commands.h"

namespace {

namespace gps = navd::drv::gps;
using navd::kRadToDeg;

struct Opts {
  std::string file, protocol = "auto";
  int leap_seconds = 18;
};


class JsonPrinter : public gps::EpochSink {
 public:
  void epoch(const gps::GpsEpoch& e) override {
    char t[32];
    gps::format_iso8601(gps::gps_ns_to_unix_ns(e.gps_ns, e.leap_s), t);
    line_.clear();
    add("{\"class\":\"TPV\",\"protocol\":\"%s\",\"time\":\"%s\"",
        gps::protocol_name(e.protocol), t);
    add(",\"gpsWeek\":%d,\"gpsTow\":%.3f,\"leapSeconds\":%d", gps::gps_week(e.gps_ns),
        1e-9 * static_cast<double>(gps::gps_tow_ns(e.gps_ns)), e.leap_s);
    add(",\"fix\":\"%s\"", gps::fix_name(e.fix));
    add(",\"lat\":%.9f,\"lon\":%.9f", e.lat_rad * kRadToDeg, e.lon_rad * kRadToDeg);
    opt(",\"altHAE\":%.3f", e.h_m);
    opt(",\"altMSL\":%.3f", e.alt_msl_m);
    if (e.v_ne_mps) add(",\"velN\":%.3f,\"velE\":%.3f", e.v_ne_mps->x(), e.v_ne_mps->y());
    opt(",\"velD\":%.3f", e.v_d_mps);
    if (e.num_sv) add(",\"nSat\":%d", *e.num_sv);
    opt(",\"hdop\":%.2f", e.hdop);
    opt(",\"vdop\":%.2f", e.vdop);
    opt(",\"pdop\":%.2f", e.pdop);
    if (e.sigma_r_n_m) {
      add(",\"sigN\":%.3f,\"sigE\":%.3f,\"sigD\":%.3f", e.sigma_r_n_m->x(), e.sigma_r_n_m->y(),
          e.sigma_r_n_m->z());
    }
    opt(",\"sigV\":%.3f", e.sigma_v_mps);
    line_ += "}\n";
    std::fputs(line_.c_str(), stdout);
  }

 private:
  template <class... A>
  void add(const char* fmt, A... a) {
    char b[256];
    std::snprintf(b, sizeof b, fmt, a...);
    line_ += b;
  }
  template <class T>
  void opt(const char* fmt, const std::optional<T>& v) {
    if (v) add(fmt, *v);
  }
  std::string line_;
};

int do_decode(const Opts& o) {
  std::ifstream in(o.file, std::ios::binary);
  if (!in) {
    std::cerr << "navtool decode: cannot read " << o.file << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  gps::GpsEpochDecoder dec(gps::parse_protocol(o.protocol.c_str()), o.leap_seconds);
  JsonPrinter printer;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    dec.feed(reinterpret_cast<const std::uint8_t*>(buf), static_cast<std::size_t>(in.gcount()), 0,
             printer);
  }
  if (in.bad()) {
    std::cerr << "navtool decode: read error in " << o.file << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  dec.finish(0, printer);
  const gps::LexerCounters& l = dec.lexer_counters();
  const gps::AssemblerCounters& a = dec.assembler_counters();
  std::cerr << "navtool decode: " << o.file << ": " << a.epochs << " epochs; packets: nmea "
            << l.nmea << ", ubx " << l.ubx << ", novatel " << l.novatel << ", not used "
            << dec.parse_counters().unparsed << "; checksum errors " << l.checksum_errors
            << ", length errors " << l.length_errors << ", garbage bytes " << l.garbage_bytes
            << "; epochs dropped: no time " << a.no_time << ", no position " << a.no_position
            << "; late messages " << a.late << ", NMEA beside binary " << a.nmea_ignored << "\n";
  return 0;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "decode", "Print the navigation epochs of a raw GPS receiver capture as JSON lines");
  auto opts = std::make_shared<Opts>();
  sub->add_option("FILE", opts->file, "raw receiver bytes (NMEA, UBX, NovAtel binary)")
      ->required();
  sub->add_option("--protocol", opts->protocol, "accept only this protocol")
      ->check(CLI::IsMember({"auto", "nmea", "ubx", "novatel"}))
      ->default_val("auto");
  sub->add_option("--leap-seconds", opts->leap_seconds,
                  "GPS - UTC until the receiver says (NAV-PVT)")
      ->default_val(18)
      ->check(CLI::Range(0, 100));
  navd::tool::set_action(sub, [opts] { return do_decode(*opts); });
});
