// Invariants the CSV and importer targets share: what a reader hands on is a
// sample the filter can take.
#pragma once

#include <cmath>
#include <vector>

#include "core/samples.h"
#include "io/nav_table.h"
#include "io/read_report.h"
#include "tests/fuzz/fuzz_support.h"

namespace navd::fuzz {

/// Strictly increasing times, finite values, as many samples as rows read.
inline void check_imu(const io::ReadResult<std::vector<ImuSample>>& r) {
  FUZZ_CHECK(r.report.rows_read == r.data.size());
  for (std::size_t i = 0; i < r.data.size(); ++i) {
    const ImuSample& s = r.data[i];
    FUZZ_CHECK(i == 0 || s.t_ns > r.data[i - 1].t_ns);
    FUZZ_CHECK(s.w_ib_b_radps.allFinite() && s.f_b_mps2.allFinite());
    FUZZ_CHECK(!s.has_temperature || s.temp_a_C.allFinite());
  }
}

/// Strictly increasing times; a finite position within +-90 deg latitude and
/// +-180 deg longitude; finite, non-negative sigmas; a finite velocity where
/// the sample has one.
inline void check_gps(const io::ReadResult<std::vector<GpsSample>>& r) {
  FUZZ_CHECK(r.report.rows_read == r.data.size());
  for (std::size_t i = 0; i < r.data.size(); ++i) {
    const GpsSample& s = r.data[i];
    FUZZ_CHECK(i == 0 || s.t_ns > r.data[i - 1].t_ns);
    FUZZ_CHECK(std::isfinite(s.lat_rad) && std::abs(s.lat_rad) <= M_PI / 2);
    FUZZ_CHECK(std::isfinite(s.lon_rad) && std::abs(s.lon_rad) <= M_PI);
    FUZZ_CHECK(std::isfinite(s.h_m));
    FUZZ_CHECK(s.sigma_r_n_m.allFinite() && s.sigma_r_n_m.minCoeff() >= 0.0);
    FUZZ_CHECK(std::isfinite(s.sigma_v_mps) && s.sigma_v_mps >= 0.0);
    FUZZ_CHECK(!s.has_velocity || s.v_n_mps.head<2>().allFinite());
    FUZZ_CHECK(!s.has_vertical_velocity || std::isfinite(s.v_n_mps.z()));
  }
}

/// Strictly increasing t_s, as many rows as read.
inline void check_table(const io::ReadResult<io::NavTable>& r) {
  FUZZ_CHECK(r.report.rows_read == r.data.rows());
  const auto t = r.data.find("t_s");
  if (r.data.rows() == 0) return;
  FUZZ_CHECK(t.has_value());
  for (std::size_t i = 1; i < r.data.rows(); ++i) FUZZ_CHECK(r.data(i, *t) > r.data(i - 1, *t));
}

}  // namespace navd::fuzz
