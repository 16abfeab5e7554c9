// navtool mon: navd's live NAV and STATUS datagrams in a terminal, refreshed
// in place (like gpsd's cgps), one summary line per interval when stdout is
// not a terminal, or the raw datagrams with --json; --csv keeps the NAV
// datagrams as a solution.csv for `navtool eval`. SIGINT and SIGTERM end it
// as --timeout does (the last summary, the CSV written).
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "config/udp_output.h"
#include "tools/mon/mon_view.h"
#include "tools/mon/nav_table_log.h"
#include "tools/mon/udp_listener.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

using Clock = std::chrono::steady_clock;

struct MonOptions {
  std::vector<std::string> listen{"127.0.0.1:" + std::to_string(kJsonUdpPort)};
  bool json = false;
  bool lines = false;
  long count = 0;
  double timeout_s = 0.0;
  double interval_s = 1.0;
  std::string csv;
  double clock_offset_s = 0.0;
};

volatile sig_atomic_t g_stop = 0;

// Without SA_RESTART, so that the listener's poll returns at once.
void stop_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = [](int) { g_stop = 1; };
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int terminal_width() {
  winsize w{};
  return ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0 ? w.ws_col : 80;
}

// Home, the screen's lines each clearing its rest, then clear below: the
// screen is rewritten in place, without the flicker of clearing it first.
void draw(const mon::MonView& view) {
  std::string out = "\x1b[H";
  const std::string s = view.screen(terminal_width());
  for (std::size_t b = 0, e; (e = s.find('\n', b)) != std::string::npos; b = e + 1)
    out += s.substr(b, e - b) + "\x1b[K\n";
  std::cout << out << "\x1b[J" << std::flush;
}

int run_mon(const MonOptions& o) {
  mon::UdpListener listener(o.listen);
  mon::MonView view;
  mon::NavTableLog nav_log(o.clock_offset_s);
  stop_on_signals();
  const bool screen = !o.json && !o.lines && isatty(STDOUT_FILENO);
  const auto start = Clock::now();
  const auto deadline = o.timeout_s > 0.0
                            ? start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(o.timeout_s))
                            : Clock::time_point::max();
  const auto interval = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(o.interval_s));
  const auto redraw = std::chrono::milliseconds(100);
  auto next_line = start + interval, last_draw = start - redraw;
  long received = 0;
  bool unshown = false;
  if (screen) std::cout << "\x1b[H\x1b[2J" << std::flush;
  std::string d;
  while ((o.count == 0 || received < o.count) && !g_stop) {
    const auto now = Clock::now();
    if (now >= deadline) break;
    const auto wait = std::min<Clock::duration>(deadline - now, std::chrono::milliseconds(100));
    if (listener.receive(d, static_cast<int>(
                                std::chrono::duration_cast<std::chrono::milliseconds>(wait).count()) + 1)) {
      ++received;
      if (!o.csv.empty()) nav_log.take(nlohmann::json::parse(d, nullptr, false));
      if (o.json) {
        std::cout << d << (d.empty() || d.back() != '\n' ? "\n" : "") << std::flush;
        continue;
      }
      unshown |= view.take(d.data(), d.size());
    }
    const auto t = Clock::now();
    if (screen && unshown && t - last_draw >= redraw) {
      draw(view);
      last_draw = t;
      unshown = false;
    } else if (!screen && !o.json && t >= next_line) {
      if (unshown) std::cout << view.summary() << "\n" << std::flush;
      unshown = false;
      next_line += interval * ((t - next_line) / interval + 1);
    }
  }
  if (!o.json && unshown) {
    if (screen) draw(view);
    else std::cout << view.summary() << "\n" << std::flush;
  }
  if (!o.csv.empty())
    nav_log.write(o.csv, "navtool mon: NAV datagrams; t_s = t_mono_s - " + std::to_string(o.clock_offset_s));
  if (received == 0) {
    std::cerr << "navtool mon: no datagram arrived";
    for (const std::string& l : o.listen) std::cerr << " " << l;
    std::cerr << "\n";
    return 1;
  }
  return 0;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("mon", "Show navd's live NAV and STATUS datagrams (UDP)");
  auto o = std::make_shared<MonOptions>();
  sub->add_option("--listen", o->listen, "ADDRESS:PORT to listen on (repeatable; multicast joins)")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "print each datagram as it arrives");
  sub->add_flag("--lines", o->lines, "one summary line per interval even on a terminal");
  sub->add_option("--interval", o->interval_s, "seconds between summary lines")
      ->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--count", o->count, "stop after this many datagrams (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--timeout", o->timeout_s, "stop after this many seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--csv", o->csv, "write the NAV datagrams as a solution.csv (for navtool eval) at the end");
  sub->add_option("--clock-offset", o->clock_offset_s,
                  "with --csv: t_s = t_mono_s minus this (a replay's monotonic time of recording time 0)")
      ->capture_default_str();
  set_action(sub, [o] { return run_mon(*o); });
});

}  // namespace
}  // namespace navd::tool
