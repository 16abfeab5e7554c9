// Faults injected into the simulated van drive (issue 14, section 3): a NaN
// and an absurd value (1e9 in SI) in each input, duplicated and out-of-order
// samples, a gap in the IMU stream, its rate halving and doubling on the
// fly. Each is run against the same drive without the fault and must be
// refused or bridged, counted by its counter and by no other, flagged where
// the navigator says it is (an IMU value degrades the status), and leave a
// solution that is back with the clean run's within a stated bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"

namespace navd::test {
namespace {

constexpr double kFault_s = 100.0;   // moving, 40 s after the van moves off
constexpr double kDuration_s = 125.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAbsurd = 1e9;

const sim::Simulation& van() {
  static const sim::Simulation s = sim::simulate(sim::load_scenario("van"), 1, kDuration_s);
  return s;
}

const sim::Simulation& thermal() {
  static const sim::Simulation s = sim::simulate(sim::load_scenario("thermal"), 1, kDuration_s);
  return s;
}

template <class T>
std::size_t index_at(const std::vector<T>& v, double t_s) {
  std::size_t i = 0;
  while (i + 1 < v.size() && v[i].t_ns < s_to_ns(t_s)) ++i;
  return i;
}

Drive run(const sim::Simulation& sim, const NavdConfig& cfg, const runtime::RunInputs& in) {
  return run_inputs(in, cfg, sim::truth_table(sim.truth), 0.0);
}

// Largest difference between the two runs' solutions at epochs from from_s on
// (matched by time): horizontal position (m) and heading (deg).
struct Difference {
  double horizontal_m = 0.0, heading_deg = 0.0;
  std::size_t epochs = 0;
};

Difference difference(const Drive& a, const Drive& b, double from_s) {
  std::map<std::int64_t, const post::EvalEpoch*> at;
  for (const post::EvalEpoch& e : b.eval.epochs) at[s_to_ns(e.t_s)] = &e;
  Difference d;
  for (const post::EvalEpoch& e : a.eval.epochs) {
    if (e.t_s < from_s) continue;
    const auto it = at.find(s_to_ns(e.t_s));
    if (it == at.end()) continue;
    const post::EvalEpoch& f = *it->second;
    d.horizontal_m = std::max(d.horizontal_m, std::hypot(e.error(0) - f.error(0), e.error(1) - f.error(1)));
    d.heading_deg = std::max(d.heading_deg, std::fabs(e.error(8) - f.error(8)));
    ++d.epochs;
  }
  return d;
}

// Status codes (solution.csv) at the solution epochs in [from_s, to_s).
std::vector<int> statuses(const Drive& d, double from_s, double to_s) {
  std::vector<int> s;
  for (std::size_t r = 0; r < d.solution.rows(); ++r)
    if (d.solution.t_s(r) >= from_s && d.solution.t_s(r) < to_s)
      s.push_back(static_cast<int>(d.solution.value(r, "status")));
  return s;
}

using Counter = std::int64_t NavCounters::*;

struct Count {
  Counter counter;
  std::int64_t more;  // than in the clean run
};

struct Case {
  const char* name;
  std::function<void(runtime::RunInputs&)> inject;
  std::vector<Count> counts;  // what counts the fault; every other counter as in the clean run
  bool degrades;        // the status is degraded for 5 s after it
  double recovered_s;   // from this long after the fault on, within the bounds below
  double horizontal_m;  // of the clean run's solution
  double heading_deg;
};

void expect_handled(const sim::Simulation& sim, const NavdConfig& cfg, const Case& c) {
  SCOPED_TRACE(c.name);
  const Drive clean = run(sim, cfg, sim::run_inputs_of(sim));
  runtime::RunInputs in = sim::run_inputs_of(sim);
  c.inject(in);
  const Drive faulty = run(sim, cfg, in);

  NavCounters expected = clean.run.counters;
  for (const Count& k : c.counts) expected.*k.counter += k.more;
  const NavCounters& got = faulty.run.counters;
  const std::pair<const char*, Counter> counters[] = {
      {"imu_rejected", &NavCounters::imu_rejected}, {"imu_temp_invalid", &NavCounters::imu_temp_invalid},
      {"imu_gaps", &NavCounters::imu_gaps},         {"imu_coasted", &NavCounters::imu_coasted},
      {"imu_overflow", &NavCounters::imu_overflow}, {"gps_invalid", &NavCounters::gps_invalid},
      {"gps_late", &NavCounters::gps_late},         {"gps_resets", &NavCounters::gps_resets},
      {"mag_invalid", &NavCounters::mag_invalid},   {"mag_late", &NavCounters::mag_late},
      {"numerical_faults", &NavCounters::numerical_faults}};
  for (const auto& [name, k] : counters)
    EXPECT_EQ(got.*k, expected.*k) << name << ": the clean run's count plus the fault's own";

  const std::vector<int> after = statuses(faulty, kFault_s + 0.05, kFault_s + 5.0);
  const std::vector<int> later = statuses(faulty, kFault_s + 6.0, kDuration_s);
  ASSERT_FALSE(after.empty());
  const int degraded = static_cast<int>(NavStatus::Degraded);
  for (int s : after) EXPECT_EQ(s == degraded, c.degrades) << "status after the fault: " << s;
  for (int s : later) EXPECT_NE(s, degraded) << "status from 6 s after the fault";

  const Difference whole = difference(faulty, clean, 0.0);
  const Difference d = difference(faulty, clean, kFault_s + c.recovered_s);
  std::printf("[ %s ] largest difference from the clean run: %.4f m, %.4f deg; from %.1f s after the fault: "
              "%.4f m, %.4f deg over %zu epochs\n",
              c.name, whole.horizontal_m, whole.heading_deg, c.recovered_s, d.horizontal_m, d.heading_deg,
              d.epochs);
  EXPECT_GT(d.epochs, 1000u);
  EXPECT_LE(d.horizontal_m, c.horizontal_m);
  EXPECT_LE(d.heading_deg, c.heading_deg);
}

// One IMU sample's value replaced: refused, bridged as a 2-period interval
// (a gap), the status degraded for 5 s; the bridged interval costs under a
// millimetre and a hundredth of a degree.
void imu_value(const char* name, Eigen::Vector3d ImuSample::*field, double v) {
  expect_handled(van(), van().config,
                 {name,
                  [=](runtime::RunInputs& in) { (in.imu[index_at(in.imu, kFault_s)].*field)(0) = v; },
                  {{&NavCounters::imu_rejected, 1}, {&NavCounters::imu_gaps, 1}}, true, 0.0, 5e-3, 0.01});
}

TEST(FaultInjection, ImuGyroNaNIsRefusedCountedAndDegrades) {
  imu_value("gyro NaN", &ImuSample::w_ib_b_radps, kNaN);
}
TEST(FaultInjection, ImuGyroAbsurdIsRefusedCountedAndDegrades) {
  imu_value("gyro 1e9 rad/s", &ImuSample::w_ib_b_radps, kAbsurd);
}
TEST(FaultInjection, ImuAccelNaNIsRefusedCountedAndDegrades) {
  imu_value("accel NaN", &ImuSample::f_b_mps2, kNaN);
}
TEST(FaultInjection, ImuAccelAbsurdIsRefusedCountedAndDegrades) {
  imu_value("accel 1e9 m/s^2", &ImuSample::f_b_mps2, kAbsurd);
}

// One GPS fix spoiled: refused as invalid; the fixes after it bring the
// solution back within a centimetre within 2 s.
void gps_value(const char* name, std::function<void(GpsSample&)> spoil) {
  expect_handled(van(), van().config,
                 {name, [=](runtime::RunInputs& in) { spoil(in.gps[index_at(in.gps, kFault_s)]); },
                  {{&NavCounters::gps_invalid, 1}}, false, 2.0, 0.01, 0.01});
}

TEST(FaultInjection, GpsPositionNaNIsRefusedAsInvalid) {
  gps_value("GPS latitude NaN", [](GpsSample& g) { g.lat_rad = kNaN; });
}
TEST(FaultInjection, GpsPositionAbsurdIsRefusedAsInvalid) {
  gps_value("GPS height 1e9 m", [](GpsSample& g) { g.h_m = kAbsurd; });
}
TEST(FaultInjection, GpsLatitudeAbsurdIsRefusedAsInvalid) {
  gps_value("GPS latitude 1e9 rad", [](GpsSample& g) { g.lat_rad = kAbsurd; });
}
TEST(FaultInjection, GpsVelocityNaNIsRefusedAsInvalid) {
  gps_value("GPS velocity NaN", [](GpsSample& g) { g.v_n_mps(0) = kNaN; });
}
TEST(FaultInjection, GpsVelocityAbsurdIsRefusedAsInvalid) {
  gps_value("GPS velocity 1e9 m/s", [](GpsSample& g) { g.v_n_mps(0) = kAbsurd; });
}

void mag_value(const char* name, double v) {
  expect_handled(van(), van().config,
                 {name, [=](runtime::RunInputs& in) { in.mag[index_at(in.mag, kFault_s)].B_m_nT(0) = v; },
                  {{&NavCounters::mag_invalid, 1}}, false, 1.0, 0.01, 0.01});
}

TEST(FaultInjection, MagNaNIsRefusedAsInvalid) { mag_value("mag NaN", kNaN); }
TEST(FaultInjection, MagAbsurdIsRefusedAsInvalid) { mag_value("mag 1e9 nT", kAbsurd); }

// The accelerometer temperature of one sample spoiled, in the thermal
// scenario (temperatures on every sample): the temperature is left out and
// the sample used, with the filter's temperature states (18 states) and
// with the compensation before the filter (15 states).
void temperature_value(const char* name, bool states, double v) {
  NavdConfig cfg = thermal().config;
  ASSERT_TRUE(cfg.filter.states.accel_temp);
  ASSERT_GT(cfg.filter.imu.thermal.order, 0);
  cfg.filter.states.accel_temp = states;
  expect_handled(thermal(), cfg,
                 {name,
                  [=](runtime::RunInputs& in) {
                    ImuSample& s = in.imu[index_at(in.imu, kFault_s)];
                    ASSERT_TRUE(s.has_temperature);
                    s.temp_a_C(1) = v;
                  },
                  {{&NavCounters::imu_temp_invalid, 1}}, false, 0.0, 1e-3, 0.01});
}

TEST(FaultInjection, TemperatureNaNIsLeftOutWithTemperatureStates) {
  temperature_value("temperature NaN, states on", true, kNaN);
}
TEST(FaultInjection, TemperatureAbsurdIsLeftOutWithTemperatureStates) {
  temperature_value("temperature 1e9 C, states on", true, kAbsurd);
}
TEST(FaultInjection, TemperatureNaNIsLeftOutWhenCompensatedBeforeTheFilter) {
  temperature_value("temperature NaN, states off", false, kNaN);
}
TEST(FaultInjection, TemperatureAbsurdIsLeftOutWhenCompensatedBeforeTheFilter) {
  temperature_value("temperature 1e9 C, states off", false, kAbsurd);
}

// Samples repeated, swapped, missing, or at another rate.

template <class T>
void duplicate(std::vector<T>& v, std::size_t i) { v.insert(v.begin() + static_cast<std::ptrdiff_t>(i) + 1, v[i]); }

template <class T>
void swap_next(std::vector<T>& v, std::size_t i) { std::swap(v[i], v[i + 1]); }

// A duplicate is refused before it touches anything: the solution is the
// clean run's, bit for bit.
TEST(FaultInjection, DuplicatedImuSampleIsRejectedAndChangesNothing) {
  expect_handled(van(), van().config,
                 {"IMU sample twice", [](runtime::RunInputs& in) { duplicate(in.imu, index_at(in.imu, kFault_s)); },
                  {{&NavCounters::imu_rejected, 1}}, false, 0.0, 0.0, 0.0});
}

// The later of two swapped samples comes first; the earlier one is then
// rejected, and the interval that skips it is a gap.
TEST(FaultInjection, OutOfOrderImuSampleIsRejectedAndBridged) {
  expect_handled(van(), van().config,
                 {"IMU samples swapped", [](runtime::RunInputs& in) { swap_next(in.imu, index_at(in.imu, kFault_s)); },
                  {{&NavCounters::imu_rejected, 1}, {&NavCounters::imu_gaps, 1}}, false, 0.0, 5e-3, 0.01});
}

TEST(FaultInjection, DuplicatedGpsFixIsCountedLateAndChangesNothing) {
  expect_handled(van(), van().config,
                 {"GPS fix twice", [](runtime::RunInputs& in) { duplicate(in.gps, index_at(in.gps, kFault_s)); },
                  {{&NavCounters::gps_late, 1}}, false, 0.0, 0.0, 0.0});
}

// The earlier fix, arriving after the later one, is late: the later is fused.
TEST(FaultInjection, OutOfOrderGpsFixIsCountedLate) {
  expect_handled(van(), van().config,
                 {"GPS fixes swapped", [](runtime::RunInputs& in) { swap_next(in.gps, index_at(in.gps, kFault_s)); },
                  {{&NavCounters::gps_late, 1}}, false, 0.2, 0.01, 0.01});
}

TEST(FaultInjection, DuplicatedMagReadingIsCountedLateAndChangesNothing) {
  expect_handled(van(), van().config,
                 {"mag reading twice", [](runtime::RunInputs& in) { duplicate(in.mag, index_at(in.mag, kFault_s)); },
                  {{&NavCounters::mag_late, 1}}, false, 0.0, 0.0, 0.0});
}

// Half a second without IMU samples (over imu.max_gap_s = 0.1 s): one gap,
// coasted over at constant velocity. The six fixes of 100.0 to 100.5 s meet
// at the first epoch after it: the newest is fused, the five others are
// counted late. GPS pulls the solution back.
TEST(FaultInjection, ImuTimeGapIsCoastedAndRecovered) {
  ASSERT_DOUBLE_EQ(van().config.filter.imu.max_gap_s, 0.1);
  expect_handled(van(), van().config,
                 {"IMU gap of 0.5 s",
                  [](runtime::RunInputs& in) {
                    const auto from = in.imu.begin() + static_cast<std::ptrdiff_t>(index_at(in.imu, kFault_s));
                    in.imu.erase(from, from + 100);
                  },
                  {{&NavCounters::imu_gaps, 1}, {&NavCounters::imu_coasted, 1}, {&NavCounters::gps_late, 5}}, false,
                  5.0, 0.05, 0.2});
}

constexpr int kRateChangeSamples = 2000;  // 10 s at the nominal 200 Hz

// For 10 s the IMU delivers every other sample: each interval is a gap of
// two periods, integrated (under imu.max_gap_s), and counted.
TEST(FaultInjection, ImuRateHalvingIsIntegratedAndCountedAsGaps) {
  ASSERT_DOUBLE_EQ(van().config.filter.imu.rate_hz, 200.0);
  expect_handled(van(), van().config,
                 {"IMU rate halved for 10 s",
                  [](runtime::RunInputs& in) {
                    const std::size_t i0 = index_at(in.imu, kFault_s);
                    std::vector<ImuSample> kept(in.imu.begin(), in.imu.begin() + static_cast<std::ptrdiff_t>(i0));
                    for (std::size_t i = i0; i < in.imu.size(); ++i)
                      if (i >= i0 + kRateChangeSamples || (i - i0) % 2 == 1) kept.push_back(in.imu[i]);
                    in.imu = kept;
                  },
                  {{&NavCounters::imu_gaps, kRateChangeSamples / 2}}, false, 10.0, 0.01, 0.05});
}

// For 10 s the IMU delivers twice as many samples (each interval split at
// its middle, the rates interpolated): shorter intervals are integrated as
// they come, nothing is a fault and nothing is counted.
TEST(FaultInjection, ImuRateDoublingIsIntegratedWithoutFaults) {
  ASSERT_FALSE(van().imu.front().increments) << "the van's IMU gives rates";
  expect_handled(van(), van().config,
                 {"IMU rate doubled for 10 s",
                  [](runtime::RunInputs& in) {
                    const std::size_t i0 = index_at(in.imu, kFault_s);
                    std::vector<ImuSample> out(in.imu.begin(), in.imu.begin() + static_cast<std::ptrdiff_t>(i0));
                    for (std::size_t i = i0; i < in.imu.size(); ++i) {
                      if (i < i0 + kRateChangeSamples) {
                        ImuSample mid = in.imu[i];
                        mid.t_ns = (in.imu[i - 1].t_ns + in.imu[i].t_ns) / 2;
                        mid.w_ib_b_radps = 0.5 * (in.imu[i - 1].w_ib_b_radps + in.imu[i].w_ib_b_radps);
                        mid.f_b_mps2 = 0.5 * (in.imu[i - 1].f_b_mps2 + in.imu[i].f_b_mps2);
                        out.push_back(mid);
                      }
                      out.push_back(in.imu[i]);
                    }
                    in.imu = out;
                  },
                  {}, false, 10.0, 0.01, 0.05});
}

}  // namespace
}  // namespace navd::test
