// After construction the filter thread neither allocates nor blocks: its
// loop (daemon::FilterThread::step: drain, feed, publish NAV, NMEA and
// STATUS over real UDP sockets, the figures, the mailboxes) is run here on
// this thread over the van drive, with every heap allocation of this thread
// counted (tests/support/alloc_counter). SIGHUP's new destinations arrive
// through the mailbox during the run, as they do live.
#include <gtest/gtest.h>

#include <string>

#include "daemon/filter_thread.h"
#include "drivers/transport/clock.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "tests/publish/udp_socket.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/van_drive.h"

namespace navd::test {
namespace {

template <class Q, class Payload>
void push(Q& q, const Payload& p, std::int64_t t_arrival_ns) {
  typename Q::value_type r;
  r.meta.t_valid_ns = p.t_ns;
  r.meta.t_arrival_ns = t_arrival_ns;
  r.payload = p;
  q.push(r);
}

TEST(NavdFilterThread, AllocatesNothingAfterConstructionOverADrive) {
  NavdConfig cfg = load_config(van_drive_dir() + "/navd.toml");
  const runtime::LogInputs log = runtime::read_log_inputs(cfg, van_drive_dir() + "/raw.navlog");
  cfg = runtime::config_for_decoded(cfg, log.calibration);
  LoopbackReceiver nav, status, nmea, later;
  cfg.output.udp.nav = {{nav.address()}, 10.0};
  cfg.output.udp.status = {{status.address()}, 1000.0};  // every step: the whole report each time
  cfg.output.udp.nmea = {{nmea.address()}, 1.0};
  cfg.daemon.state.save_interval_s = 0.001;  // a snapshot whenever the mailbox is free
  const MagneticReference ref = runtime::magnetic_reference(cfg.filter);
  daemon::SensorQueues q(daemon::QueueSizes{});
  daemon::FilterThread ft(cfg, &ref, q, {{"imu", drv::Source::Imu, nullptr}, {"gps", drv::Source::Gps, nullptr}},
                          nullptr, nullptr);
  UdpOutputConfig moved = cfg.output.udp;
  moved.nav = {{later.address()}, 5.0};
  daemon::UdpPublisher::StreamTargets reload = daemon::UdpPublisher::resolve(moved);

  const runtime::RunInputs& in = log.inputs;
  std::size_t ig = 0, im = 0, steps = 0;
  SensorErrors snapshot;
  int snapshots = 0;
  start_counting_allocations();
  for (std::size_t i = 0; i < in.imu.size(); i += 20, ++steps) {
    const std::size_t end = std::min(in.imu.size(), i + 20);
    const std::int64_t t_end = in.imu[end - 1].t_ns;
    const std::int64_t now = drv::monotonic_ns();
    for (; ig < in.gps.size() && in.gps[ig].t_rx_ns <= t_end; ++ig) push(q.gps, in.gps[ig], now);
    for (; im < in.mag.size() && in.mag[im].t_ns <= t_end; ++im) push(q.mag, in.mag[im], now);
    for (std::size_t k = i; k < end; ++k) push(q.imu, in.imu[k], now);
    if (steps == 600) ft.offer_streams(reload);  // taken by the next step
    ft.step(now);
    // The main thread's side of the snapshot mailbox (here on this thread:
    // copying fixed-size matrices allocates nothing either).
    if (ft.take_sensor_errors(snapshot)) ++snapshots;
  }
  const long allocations = stop_counting_allocations();
  EXPECT_EQ(allocations, 0) << "break navd_test_counted_allocation in gdb to see where";
  EXPECT_GT(steps, 1000u);
  EXPECT_GT(ft.loop().feed().result().solutions, 500u);
  EXPECT_GT(snapshots, 10);
  EXPECT_GT(ft.publisher().counters(daemon::UdpStream::Nav).sent, 500);
  EXPECT_GT(ft.publisher().counters(daemon::UdpStream::Status).sent, 10);
  EXPECT_FALSE(later.receive(100).empty()) << "NAV did not move to the reloaded destination";
  EXPECT_FALSE(nav.receive(100).empty());
}

}  // namespace
}  // namespace navd::test
