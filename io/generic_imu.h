// A generic IMU text file (docs/formats.md, "Generic IMU CSV"): any column
// order, units of g or m/s^2 and deg/s or rad/s, the sensor's axes mapped to
// navd's body axes (forward-right-down), and a time that is either a column
// in seconds or a logger's tick, scaled, or mapped to GPS time through an
// RTKLIB time-tag file (io/rtklib_tag.h).
//
// The map is one string of key=value pairs separated by ';', e.g.
//   columns=ax,ay,az,gx,gy,gz,tick; accel=g; gyro=deg/s; axes=x,-y,-z; tag=imu.csv.tag
// Keys: columns (required: names of the fields in order; t or tick, ax ay az
// and gx gy gz for rates or dvx dvy dvz and dthx dthy dthz for increments,
// "-" for a field to ignore), accel (g | m/s^2), gyro (deg/s | rad/s; for
// increments deg | rad), axes (body x, y, z as signed sensor axes, default
// x,y,z), delimiter (comma | space), header (lines to skip at the top),
// tick_s (the tick's length without a tag file, default 0.001), tag (a .tag
// file; relative paths are the data file's directory's).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "core/samples.h"
#include "io/read_report.h"
#include "io/rtklib_tag.h"

namespace navd::io {

struct GenericImuMap {
  std::size_t fields = 0;        // fields per row
  std::size_t time = 0;          // the t or tick field
  bool tick = false;             // time is a tick, not seconds
  std::size_t accel[3] = {}, gyro[3] = {};
  bool increments = false;
  double accel_factor = 1.0;     // file unit to m/s^2 (or m/s)
  double gyro_factor = 1.0;      // file unit to rad/s (or rad)
  Eigen::Matrix3d C_b_s = Eigen::Matrix3d::Identity();  // sensor axes to body axes
  bool blanks = false;           // fields separated by blanks, not commas
  std::size_t header_lines = 0;
  double tick_s = 1e-3;
  std::string tag_path;          // empty: no time-tag file
};

/// Parses the map string; throws std::invalid_argument naming the key and
/// what is wrong with it.
GenericImuMap parse_generic_imu_map(const std::string& spec);

struct GenericImuResult {
  ReadResult<std::vector<ImuSample>> samples;
  std::optional<TickClock> clock;  // when the time came from a tick through a tag file
};

/// Reads the file with the map. Rows with the wrong number of fields (a
/// logger cut mid-line), non-numbers or a time that does not increase are
/// skipped and counted.
GenericImuResult read_generic_imu(const std::string& path, const GenericImuMap& map);

}  // namespace navd::io
