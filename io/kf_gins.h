// The whitespace-separated text formats of the KF-GINS / OB_GINS public
// datasets (no header; '#' comment lines allowed), read with the error policy
// of read_report.h:
//   IMU:   t_s dtheta_x dtheta_y dtheta_z dvel_x dvel_y dvel_z
//          (rad, m/s increments over the sample, body forward-right-down)
//   GNSS:  t_s lat_deg lon_deg h_m std_lat_m std_lon_m std_h_m
//          (no velocity; std_lat is the north sigma, std_lon the east one)
//   truth: week sow lat_deg lon_deg h_m vn ve vd roll_deg pitch_deg yaw_deg
// References: i2Nav-WHU/KF-GINS and OB_GINS dataset READMEs.
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/nav_table.h"
#include "io/read_report.h"

namespace navd::io {

ReadResult<std::vector<ImuSample>> read_kf_gins_imu(const std::string& path);

ReadResult<std::vector<GpsSample>> read_kf_gins_gnss(const std::string& path);

/// The truth .nav file as a NavTable with nav_columns() (t_s = sow) and the
/// GPS week in an extra column "week".
ReadResult<NavTable> read_kf_gins_nav(const std::string& path);

}  // namespace navd::io
