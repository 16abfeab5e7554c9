// navtool log info|dump|cut: inspect and extract navlog recordings
// (docs/navlog.md). Damage in a file is reported with its offset, never fatal.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "drivers/navlog/navlog_reader.h"
#include "drivers/navlog/navlog_writer.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

namespace nl = drv::navlog;
using drv::RawRecord;
using drv::RecordKind;

constexpr std::uint32_t kCanEff = 0x80000000u, kCanRtr = 0x40000000u, kCanErr = 0x20000000u;

struct Opts {
  std::string file, out;
  int stream = -1;        // dump: all streams
  std::size_t limit = 0;  // dump: no limit
  bool hex = false, config = false, calibration = false;
  double from_s = -std::numeric_limits<double>::infinity();
  double to_s = std::numeric_limits<double>::infinity();
  std::vector<int> streams;  // cut: all when empty
};

double to_s(std::int64_t t_ns) { return static_cast<double>(t_ns) * 1e-9; }
// In double: no overflow whatever times a file holds.
double rel_s(std::int64_t t_ns, std::int64_t t0_ns) {
  return (static_cast<double>(t_ns) - static_cast<double>(t0_ns)) * 1e-9;
}

std::string utc(std::int64_t unix_ns) {
  if (unix_ns == 0) return "unknown time";
  const std::time_t t = static_cast<std::time_t>(unix_ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void append_hex(const std::uint8_t* p, std::size_t n, std::string& s) {
  char b[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, i == 0 ? "%02x" : " %02x", p[i]);
    s += b;
  }
}

void append_escaped(const std::uint8_t* p, std::size_t n, std::string& s) {
  s += '"';
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t c = p[i];
    switch (c) {
      case '\r':
        s += "\\r";
        break;
      case '\n':
        s += "\\n";
        break;
      case '\t':
        s += "\\t";
        break;
      case '\\':
        s += "\\\\";
        break;
      case '"':
        s += "\\\"";
        break;
      default:
        if (c >= 0x20 && c < 0x7f) {
          s += static_cast<char>(c);
        } else {
          char b[5];
          std::snprintf(b, sizeof b, "\\x%02x", c);
          s += b;
        }
    }
  }
  s += '"';
}

// The payload decoded through the raw_record.h views; hex when the layout
// does not fit its kind.
std::string payload_text(const RawRecord& r, bool hex) {
  std::string s;
  char b[96];
  if (hex) {
    append_hex(r.data, r.size, s);
    return s;
  }
  if (r.kind == RecordKind::SerialBytes) {
    append_escaped(r.data, r.size, s);
  } else if (const auto m = drv::as_modbus(r)) {
    std::snprintf(b, sizeof b, "fn=%u unit=%u addr=%u n=%zu:", m->function, m->unit, m->address,
                  m->count);
    s += b;
    for (std::size_t i = 0; i < m->count; ++i) s += " " + std::to_string(m->reg(i));
  } else if (const auto c = drv::as_can(r)) {
    const bool eff = (c->can_id & kCanEff) != 0;
    std::snprintf(b, sizeof b, eff ? "id=0x%08" PRIx32 " ext" : "id=0x%03" PRIx32 " std",
                  c->can_id & (eff ? 0x1fffffffu : 0x7ffu));
    s += b;
    if (c->can_id & kCanRtr) s += " rtr";
    if (c->can_id & kCanErr) s += " err";
    std::snprintf(b, sizeof b, " dlc=%u flags=0x%02x:", c->length, c->flags);
    s += b;
    if (c->length > 0) s += ' ';
    append_hex(c->data, c->length, s);
  } else if (const auto g = drv::as_gpio(r)) {
    s += "line=" + std::to_string(g->line) + (g->rising ? " rising" : " falling");
  } else {
    s += "bad layout: ";
    append_hex(r.data, r.size, s);
  }
  return s;
}

// Damage and the torn tail on stderr, each with its offset.
void report_damage(const nl::NavlogReader& rd) {
  for (const nl::BadRegion& b : rd.bad_regions())
    std::cerr << rd.name() << ": offset " << b.offset << ": " << b.bytes
              << " damaged bytes skipped (CRC or length wrong)\n";
  if (rd.stats().bad_regions > rd.bad_regions().size())
    std::cerr << rd.name() << ": " << rd.stats().bad_regions << " damaged stretches in all\n";
  if (rd.tail().torn)
    std::cerr << rd.name() << ": offset " << rd.tail().offset << ": torn tail, "
              << rd.tail().bytes_lost << " bytes lost\n";
}

struct StreamStats {
  std::uint64_t records = 0, bytes = 0;
  std::int64_t first_ns = 0, last_ns = 0;
};

int do_info(const Opts& o) {
  nl::NavlogReader rd = nl::NavlogReader::open(o.file);
  const nl::Header& h = rd.header();
  std::map<std::pair<std::uint16_t, RecordKind>, StreamStats> streams;
  for (RawRecord r; rd.next(r);) {
    StreamStats& s = streams[{r.stream, r.kind}];
    if (s.records++ == 0) s.first_ns = r.t_ns;
    s.last_ns = r.t_ns;
    s.bytes += r.size;
  }
  std::printf("%s: navlog version %u, header %" PRIu64 " bytes\n", o.file.c_str(), h.version,
              rd.header_bytes());
  std::printf("created: %s by \"%s\" (monotonic %.9f s)\n", utc(h.created_unix_ns).c_str(),
              h.creator.c_str(), to_s(h.created_monotonic_ns));
  std::printf("config: %zu bytes, calibration: %zu bytes\n", h.config_toml.size(),
              h.calibration_toml.size());
  std::printf("%6s  %-6s  %9s  %11s  %17s  %17s  %10s\n", "stream", "kind", "records", "bytes",
              "first_s", "last_s", "rate_Hz");
  for (const auto& [key, s] : streams) {
    const double span = rel_s(s.last_ns, s.first_ns);
    char rate[32] = "-";
    if (s.records > 1 && span > 0) std::snprintf(rate, sizeof rate, "%.3f", (s.records - 1) / span);
    std::printf("%6u  %-6s  %9" PRIu64 "  %11" PRIu64 "  %17.9f  %17.9f  %10s\n", key.first,
                nl::kind_name(key.second).c_str(), s.records, s.bytes, to_s(s.first_ns),
                to_s(s.last_ns), rate);
  }
  const nl::ReaderStats& st = rd.stats();
  std::printf("records: %" PRIu64 ", damaged: %" PRIu64 " stretches (%" PRIu64 " bytes)\n",
              st.records, st.bad_regions, st.bytes_skipped);
  for (const nl::BadRegion& b : rd.bad_regions())
    std::printf("damaged: offset %" PRIu64 ", %" PRIu64 " bytes\n", b.offset, b.bytes);
  if (rd.tail().torn)
    std::printf("tail: torn at offset %" PRIu64 ", %" PRIu64 " bytes lost\n", rd.tail().offset,
                rd.tail().bytes_lost);
  else
    std::printf("tail: clean (%" PRIu64 " bytes)\n", rd.tail().offset);
  return 0;
}

int do_dump(const Opts& o) {
  nl::NavlogReader rd = nl::NavlogReader::open(o.file);
  if (o.config || o.calibration) {
    std::cout << (o.config ? rd.header().config_toml : rd.header().calibration_toml);
    return 0;
  }
  std::size_t printed = 0;
  bool have_first = false;
  std::int64_t first_ns = 0;
  for (RawRecord r; rd.next(r);) {
    if (!have_first) {
      first_ns = r.t_ns;
      have_first = true;
    }
    if (o.stream >= 0 && r.stream != o.stream) continue;
    std::printf("%.9f +%.6f stream=%u %s len=%zu %s\n", to_s(r.t_ns), rel_s(r.t_ns, first_ns),
                r.stream, nl::kind_name(r.kind).c_str(), r.size, payload_text(r, o.hex).c_str());
    if (o.limit > 0 && ++printed == o.limit) return 0;
  }
  std::fflush(stdout);
  report_damage(rd);
  return 0;
}

int do_cut(const Opts& o) {
  namespace fs = std::filesystem;
  if (fs::exists(o.out) && fs::equivalent(o.file, o.out))
    throw std::runtime_error(o.out + ": the output would overwrite the input");
  nl::NavlogReader rd = nl::NavlogReader::open(o.file);
  const std::set<int> wanted(o.streams.begin(), o.streams.end());
  // Bounds in whole ns, so 0.5 s selects a record 500000000 ns in exactly.
  const double from_ns = std::round(o.from_s * 1e9), to_ns = std::round(o.to_s * 1e9);
  nl::WriterOptions wo;
  wo.flush_interval_ms = std::numeric_limits<std::int64_t>::max() / 2'000'000;  // only when full
  auto w = nl::NavlogWriter::create(o.out, rd.header(), wo);
  bool have_first = false;
  std::int64_t first_ns = 0;
  for (RawRecord r; rd.next(r);) {
    if (!have_first) {
      first_ns = r.t_ns;
      have_first = true;
    }
    const double t_ns = static_cast<double>(r.t_ns) - static_cast<double>(first_ns);
    if (t_ns < from_ns || t_ns >= to_ns) continue;
    if (!wanted.empty() && wanted.count(r.stream) == 0) continue;
    w->record(r);
  }
  w->close();
  report_damage(rd);
  std::printf("%s: %" PRIu64 " of %" PRIu64 " records\n", o.out.c_str(), w->records_written(),
              rd.stats().records);
  return 0;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* log = app.add_subcommand("log", "Inspect and extract navlog raw recordings");
  log->require_subcommand(1);
  auto o = std::make_shared<Opts>();

  auto* info = log->add_subcommand("info", "Header, per-stream records and rates, tail state");
  info->add_option("file", o->file, "navlog file")->required();

  auto* dump = log->add_subcommand("dump", "One line per record, or the header texts");
  dump->add_option("file", o->file, "navlog file")->required();
  dump->add_option("--stream", o->stream, "only this stream id");
  dump->add_option("--limit", o->limit, "stop after this many records");
  dump->add_flag("--hex", o->hex, "payloads as hex bytes");
  auto* config = dump->add_flag("--config", o->config, "print the config text of the header");
  dump->add_flag("--calibration", o->calibration, "print the calibration text of the header")
      ->excludes(config);

  auto* cut = log->add_subcommand("cut", "Write the selected records to a new navlog");
  cut->add_option("file", o->file, "navlog file")->required();
  cut->add_option("--out", o->out, "the new navlog")->required();
  cut->add_option("--from-s", o->from_s, "from this time (s after the first record), inclusive");
  cut->add_option("--to-s", o->to_s, "to this time (s after the first record), exclusive");
  cut->add_option("--stream", o->streams, "only these stream ids (comma-separated)")
      ->delimiter(',');

  set_action(log, [o, info, dump] {
    if (info->parsed()) return do_info(*o);
    if (dump->parsed()) return do_dump(*o);
    return do_cut(*o);
  });
});

}  // namespace
}  // namespace navd::tool
