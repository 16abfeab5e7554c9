// Encoding a datagram allocates nothing: the filter thread may encode after
// start (issue 9: the filter thread neither allocates nor blocks). The
// global operator new of this test program counts, while armed, on the
// thread that armed it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "publish_fixture.h"
#include "runtime/nmea_output.h"
#include "runtime/status_report.h"

namespace {
thread_local bool g_armed = false;
thread_local long g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (g_armed) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace navd::runtime {
namespace {

TEST(PublishAllocation, EncodingNavStatusAndNmeaAllocatesNothing) {
  StateSelection sel;
  sel.mag_bias = true;
  const StateLayout L(sel);
  Solution s = test::known_solution();
  s.sigma = StateVector::Ones(L.n());
  const GpsTime t = test::known_time();
  StatusReport r;
  r.sensors[0].name = "imu";
  r.n_sensors = 1;
  NmeaOutputConfig nmea;
  static char buf[8192];
  g_allocations = 0;
  g_armed = true;
  const std::size_t a = encode_nav(s, t, "navd", buf, sizeof buf);
  set_sensor_errors(s, L, r);
  const std::size_t b = encode_status(r, "navd", buf, sizeof buf);
  const std::size_t c = encode_nmea_sentences(s, t, nmea, buf, sizeof buf);
  g_armed = false;
  EXPECT_GT(a, 0u);
  EXPECT_GT(b, 0u);
  EXPECT_GT(c, 0u);
  EXPECT_EQ(g_allocations, 0);
  // The counter counts: a std::string of 100 characters allocates.
  g_armed = true;
  const std::string probe(100, 'x');
  g_armed = false;
  EXPECT_EQ(g_allocations, 1);
}

}  // namespace
}  // namespace navd::runtime
