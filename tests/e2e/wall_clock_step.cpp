// LD_PRELOAD into navd for the wall-clock fault test: the system time steps
// while navd runs, as when it is set by hand or stepped by NTP or chrony.
// CLOCK_REALTIME (and CLOCK_REALTIME_COARSE, gettimeofday, time) read through
// this library jump forward by NAVD_TEST_STEP_S seconds NAVD_TEST_STEP_AT_S
// seconds after it is loaded, and back by twice that at twice the time.
// Every other clock passes as it is. The file NAVD_TEST_STEP_MARK gets
// "loaded" at start and the number of wall-clock reads at exit. To check
// the test, NAVD_TEST_STEP_CLOCK=monotonic steps CLOCK_MONOTONIC instead:
// what a navd timing itself on the wall clock would see.
#include <dlfcn.h>
#include <sys/time.h>
#include <time.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

using ClockGettime = int (*)(clockid_t, timespec*);

ClockGettime real_clock_gettime() {
  static const auto f = reinterpret_cast<ClockGettime>(dlsym(RTLD_NEXT, "clock_gettime"));
  return f;
}

double env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : 0.0;
}

std::int64_t mono_ns() {
  timespec t{};
  real_clock_gettime()(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1'000'000'000LL + t.tv_nsec;
}

struct Step {
  Step() : start_ns(mono_ns()), step_ns(static_cast<std::int64_t>(env("NAVD_TEST_STEP_S") * 1e9)),
        at_ns(static_cast<std::int64_t>(env("NAVD_TEST_STEP_AT_S") * 1e9)) {
    if (const char* m = std::getenv("NAVD_TEST_STEP_MARK"))
      if (FILE* f = std::fopen(m, "w")) {
        std::fputs("loaded\n", f);
        std::fclose(f);
      }
  }
  ~Step() {
    if (const char* m = std::getenv("NAVD_TEST_STEP_MARK"))
      if (FILE* f = std::fopen(m, "a")) {
        std::fprintf(f, "realtime_reads %llu\n", static_cast<unsigned long long>(reads.load()));
        std::fclose(f);
      }
  }
  std::int64_t offset_ns() const {
    const std::int64_t t = mono_ns() - start_ns;
    return at_ns <= 0 || t < at_ns ? 0 : t < 2 * at_ns ? step_ns : -step_ns;
  }
  std::int64_t start_ns, step_ns, at_ns;
  std::atomic<unsigned long long> reads{0};
};

Step& step() {
  static Step s;
  return s;
}

// Loaded with the library, so the mark says it was preloaded even when
// navd never reads the wall clock.
[[maybe_unused]] const Step& g_loaded = step();

void shift(timespec* ts) {
  ++step().reads;
  const std::int64_t t = ts->tv_sec * 1'000'000'000LL + ts->tv_nsec + step().offset_ns();
  ts->tv_sec = t / 1'000'000'000LL;
  ts->tv_nsec = t % 1'000'000'000LL;
}

}  // namespace

extern "C" int clock_gettime(clockid_t id, timespec* ts) noexcept {
  static const bool monotonic = [] {
    const char* c = std::getenv("NAVD_TEST_STEP_CLOCK");
    return c && std::string_view(c) == "monotonic";
  }();
  const int r = real_clock_gettime()(id, ts);
  const bool stepped = monotonic ? id == CLOCK_MONOTONIC : id == CLOCK_REALTIME || id == CLOCK_REALTIME_COARSE;
  if (r == 0 && stepped) shift(ts);
  return r;
}

extern "C" int gettimeofday(timeval* tv, void*) noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  tv->tv_sec = ts.tv_sec;  // declared nonnull
  tv->tv_usec = ts.tv_nsec / 1000;
  return 0;
}

extern "C" time_t time(time_t* out) noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  if (out) *out = ts.tv_sec;
  return ts.tv_sec;
}
