// LD_PRELOAD into navd live for the latency and tick figures of
// docs/daemon.md (scripts/figures), measured at navd's system calls, without
// changing the daemon:
// - an IMU sample's arrival: the return of the recv() that completes a
//   Modbus TCP response (the run's only Modbus TCP link is the ADC card's)
//   whose registers differ from the previous response's (a ring read that
//   brought new scans);
// - a filter tick: the return of read() on navd's timerfd; its lateness is
//   measured against the timer's own grid (timerfd_settime's first expiry
//   plus the expirations counted so far times the period);
// - a NAV datagram's send: the entry of its sendto().
// The latency of a NAV datagram is its send minus the newest IMU arrival
// before the tick that sent it. At exit the figures go to the file
// NAVD_PROBE_OUT, one "latency_us V" or "tick_late_us V" line each.
#include <dlfcn.h>
#include <sys/socket.h>
#include <sys/timerfd.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1'000'000'000LL + t.tv_nsec;
}

template <class F>
F real(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

constexpr std::size_t kMax = 1 << 18;  // 22 minutes of ticks at 200 Hz

struct Probe {
  ~Probe() {
    const char* path = std::getenv("NAVD_PROBE_OUT");
    if (!path) return;
    FILE* f = std::fopen(path, "w");
    if (!f) return;
    for (std::size_t i = 0; i < n_latency; ++i) std::fprintf(f, "latency_us %.1f\n", latency_ns[i] * 1e-3);
    for (std::size_t i = 0; i < n_late; ++i) std::fprintf(f, "tick_late_us %.1f\n", late_ns[i] * 1e-3);
    std::fclose(f);
  }
  // The sensor thread's Modbus responses.
  std::uint8_t response[1024];
  std::size_t response_n = 0;
  std::uint8_t previous[1024];
  std::size_t previous_n = 0;
  std::atomic<std::int64_t> imu_arrival_ns{0};
  // The filter thread's timer and ticks.
  std::atomic<int> timer_fd{-1};
  std::int64_t first_expiry_ns = 0, period_ns = 0;
  std::uint64_t expirations = 0;
  std::int64_t tick_imu_arrival_ns = 0;
  std::int64_t latency_ns[kMax];
  std::int64_t late_ns[kMax];
  std::size_t n_latency = 0, n_late = 0;
};

Probe g_probe;

bool is_stream_socket(int fd) {
  int type = 0;
  socklen_t n = sizeof type;
  return getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &n) == 0 && type == SOCK_STREAM;
}

// A Modbus TCP ADU: the MBAP header's length (bytes 4-5) counts what follows byte 5.
void take_response_bytes(const std::uint8_t* b, std::size_t n) {
  Probe& p = g_probe;
  if (p.response_n + n > sizeof p.response) p.response_n = 0;
  std::memcpy(p.response + p.response_n, b, n);
  p.response_n += n;
  if (p.response_n < 6) return;
  const std::size_t total = 6 + (static_cast<std::size_t>(p.response[4]) << 8 | p.response[5]);
  if (p.response_n < total) return;
  // Bytes 0-1 are the transaction id: compare from the unit id on.
  const bool fresh = total != p.previous_n || std::memcmp(p.response + 6, p.previous + 6, total - 6) != 0;
  if (fresh) p.imu_arrival_ns.store(now_ns(), std::memory_order_release);
  std::memcpy(p.previous, p.response, total);
  p.previous_n = total;
  p.response_n = 0;
}

}  // namespace

extern "C" ssize_t recv(int fd, void* buf, size_t n, int flags) {
  static const auto f = real<ssize_t (*)(int, void*, size_t, int)>("recv");
  const ssize_t r = f(fd, buf, n, flags);
  if (r > 0 && is_stream_socket(fd)) take_response_bytes(static_cast<const std::uint8_t*>(buf), static_cast<std::size_t>(r));
  return r;
}

extern "C" int timerfd_create(int clockid, int flags) noexcept {
  static const auto f = real<int (*)(int, int)>("timerfd_create");
  const int fd = f(clockid, flags);
  if (clockid == CLOCK_MONOTONIC) g_probe.timer_fd = fd;
  return fd;
}

extern "C" int timerfd_settime(int fd, int flags, const itimerspec* spec, itimerspec* old) noexcept {
  static const auto f = real<int (*)(int, int, const itimerspec*, itimerspec*)>("timerfd_settime");
  if (fd == g_probe.timer_fd) {
    const std::int64_t value = spec->it_value.tv_sec * 1'000'000'000LL + spec->it_value.tv_nsec;
    g_probe.first_expiry_ns = (flags & TFD_TIMER_ABSTIME) ? value : now_ns() + value;
    g_probe.period_ns = spec->it_interval.tv_sec * 1'000'000'000LL + spec->it_interval.tv_nsec;
  }
  return f(fd, flags, spec, old);
}

extern "C" ssize_t read(int fd, void* buf, size_t n) {
  static const auto f = real<ssize_t (*)(int, void*, size_t)>("read");
  const ssize_t r = f(fd, buf, n);
  Probe& p = g_probe;
  if (fd == p.timer_fd && r == sizeof(std::uint64_t)) {
    const std::int64_t t = now_ns();
    std::uint64_t e = 0;
    std::memcpy(&e, buf, sizeof e);
    p.expirations += e;
    const std::int64_t due = p.first_expiry_ns + static_cast<std::int64_t>(p.expirations - 1) * p.period_ns;
    if (p.n_late < kMax) p.late_ns[p.n_late++] = t - due;
    p.tick_imu_arrival_ns = p.imu_arrival_ns.load(std::memory_order_acquire);
  }
  return r;
}

extern "C" ssize_t sendto(int fd, const void* buf, size_t n, int flags, const sockaddr* to, socklen_t len) {
  static const auto f = real<ssize_t (*)(int, const void*, size_t, int, const sockaddr*, socklen_t)>("sendto");
  static constexpr char kNav[] = "{\"class\":\"NAV\"";
  Probe& p = g_probe;
  if (n >= sizeof kNav - 1 && std::memcmp(buf, kNav, sizeof kNav - 1) == 0 && p.tick_imu_arrival_ns > 0 &&
      p.n_latency < kMax)
    p.latency_ns[p.n_latency++] = now_ns() - p.tick_imu_arrival_ns;
  return f(fd, buf, n, flags, to, len);
}
