// navtool decode: the navigation epochs of a raw receiver capture, or of the
// GPS stream of a recording, as JSON lines, like gpsd's gpsdecode
// (docs/gps.md); a summary of what was decoded and ignored on stderr.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "core/units.h"
#include "drivers/gps/gps_epoch_decoder.h"
#include "drivers/gps/gps_json.h"
#include "drivers/navlog/navlog_reader.h"
#include "runtime/log_inputs.h"
#include "tools/navtool/commands.h"

namespace {

namespace gps = navd::drv::gps;
using navd::kRadToDeg;

struct Opts {
  std::string file, protocol = "auto";
  int leap_seconds = 18;
  bool log = false, protocol_given = false, leap_given = false;
};

// Lines gathered in a large buffer: one write per 64 KiB, not one per epoch.
class JsonPrinter : public gps::EpochSink {
 public:
  ~JsonPrinter() override { flush(); }
  void epoch(const gps::GpsEpoch& e) override {
    if (n_ + gps::kMaxTpvChars > sizeof buf_) flush();
    n_ += gps::format_tpv(e, buf_ + n_);
  }
  void flush() {
    std::fwrite(buf_, 1, n_, stdout);
    std::fflush(stdout);
    n_ = 0;
  }

 private:
  char buf_[1 << 16];
  std::size_t n_ = 0;
};

void summary(const std::string& file, const gps::GpsEpochDecoder& dec) {
  const gps::LexerCounters& l = dec.lexer_counters();
  const gps::AssemblerCounters& a = dec.assembler_counters();
  std::cerr << "navtool decode: " << file << ": " << a.epochs << " epochs; packets: nmea "
            << l.nmea << ", ubx " << l.ubx << ", novatel " << l.novatel << ", not used "
            << dec.parse_counters().unparsed << "; checksum errors " << l.checksum_errors
            << ", length errors " << l.length_errors << ", garbage bytes " << l.garbage_bytes
            << "\n  epochs dropped: no time " << a.no_time << ", no position " << a.no_position
            << ", NMEA beside binary " << a.nmea_ignored << "; held for a date " << a.held
            << "; late messages " << a.late << "\n  by type (used/not used):";
  const gps::PacketTally& t = dec.tally();
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::cerr << ' ' << gps::PacketTally::name(t[i]) << ' ' << t[i].used << '/' << t[i].not_used;
  }
  if (t.other() > 0) std::cerr << " other " << t.other();
  std::cerr << "\n  not used: types not decoded, or fields malformed\n";
}

int decode_capture(const Opts& o, gps::GpsEpochDecoder& dec, JsonPrinter& printer) {
  std::ifstream in(o.file, std::ios::binary);
  if (!in) {
    std::cerr << "navtool decode: cannot read " << o.file << ": " << std::strerror(errno) << "\n";
    return 1;
  }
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
  return 0;
}

// The recording's own GPS settings (its header's config) unless given on the command line.
int decode_log(const Opts& o) {
  const navd::NavdConfig cfg = navd::runtime::config_from_log(o.file);
  const gps::GpsDecoderConfig& g = cfg.devices.gps;
  gps::GpsEpochDecoder dec(o.protocol_given ? gps::parse_protocol(o.protocol.c_str()) : g.protocol,
                           o.leap_given ? o.leap_seconds : g.leap_seconds);
  JsonPrinter printer;
  auto rd = navd::drv::navlog::NavlogReader::open(o.file);
  std::int64_t t_ns = 0;
  for (navd::drv::RawRecord r; rd.next(r);) {
    if (r.stream != g.gps_stream || r.kind != navd::drv::RecordKind::SerialBytes) continue;
    dec.feed(r.data, r.size, r.t_ns, printer);
    t_ns = r.t_ns;
  }
  dec.finish(t_ns, printer);
  printer.flush();
  summary(o.file + " (stream " + std::to_string(g.gps_stream) + ")", dec);
  return 0;
}

int do_decode(const Opts& o) {
  if (o.log) return decode_log(o);
  gps::GpsEpochDecoder dec(gps::parse_protocol(o.protocol.c_str()), o.leap_seconds);
  JsonPrinter printer;
  const int status = decode_capture(o, dec, printer);
  printer.flush();
  if (status == 0) summary(o.file, dec);
  return status;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "decode", "Print the navigation epochs of a raw GPS receiver capture as JSON lines");
  auto opts = std::make_shared<Opts>();
  sub->add_option("FILE", opts->file, "raw receiver bytes (NMEA, UBX, NovAtel binary)")
      ->required();
  sub->add_flag("--log", opts->log,
                "FILE is a navlog recording: decode its GPS stream with its header's settings");
  auto* protocol = sub->add_option("--protocol", opts->protocol, "accept only this protocol")
                       ->check(CLI::IsMember({"auto", "nmea", "ubx", "novatel"}))
                       ->default_val("auto");
  auto* leap = sub->add_option("--leap-seconds", opts->leap_seconds,
                               "GPS - UTC until the receiver says (NAV-PVT, NAV-TIMEGPS)")
                   ->default_val(18)
                   ->check(CLI::Range(0, 100));
  navd::tool::set_action(sub, [opts, protocol, leap] {
    opts->protocol_given = protocol->count() > 0;
    opts->leap_given = leap->count() > 0;
    return do_decode(*opts);
  });
});
