// A short run of one observability-study scenario (docs/observability/) with
// the paper's aiding: GPS position only, no ZUPT, ZARU or non-holonomic
// constraint; the magnetometer fused or only aligning the heading.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "runtime/magnetic_setup.h"
#include "tools/obs/observability_run.h"
#include "tools/sim/simulator.h"

namespace navd::test {

struct ObsCase {
  std::string scenario;  // obs-static, obs-straight, obs-circles, obs-manoeuvre
  double duration_s = 0.0;
  bool mag = true;
  bool scale_and_misalignment = false;
  double from_s = 0.0;
  double chunk_s = 1.0;
};

inline const sim::Simulation& simulated(const std::string& scenario, double duration_s) {
  static std::map<std::pair<std::string, double>, sim::Simulation> cache;
  auto it = cache.find({scenario, duration_s});
  if (it == cache.end())
    it = cache.emplace(std::make_pair(scenario, duration_s),
                       sim::simulate(sim::load_scenario(std::string(NAVD_SOURCE_DIR) + "/docs/observability/" +
                                                        scenario + ".toml"),
                                     3, duration_s))
             .first;
  return it->second;
}

inline NavdConfig case_config(const ObsCase& c) {
  NavdConfig cfg = simulated(c.scenario, c.duration_s).config;
  StateSelection& s = cfg.filter.states;
  s.accel_scale = s.accel_nonorth = s.gyro_scale = s.gyro_misalign = c.scale_and_misalignment;
  cfg.filter.constraints.zupt = cfg.filter.constraints.zaru = cfg.filter.constraints.nhc = false;
  cfg.filter.gps.fuse_velocity = false;
  return cfg;
}

inline obs::ObsResult run_case(const ObsCase& c) {
  const NavdConfig cfg = case_config(c);
  const auto ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  obs::ObsOptions opt;
  opt.from_s = c.from_s;
  opt.chunk_s = c.chunk_s;
  opt.mag_alignment_only = !c.mag;
  return obs::run_observability(cfg, ref.get(), sim::run_inputs_of(simulated(c.scenario, c.duration_s)), opt);
}

/// The index of a state by its name in the result; -1 when absent.
inline int state_index(const obs::ObsResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.names.size(); ++i)
    if (r.names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace navd::test
