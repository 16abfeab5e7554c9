// What navd published, as a solution.csv: the NAV datagrams (docs/status.md)
// as rows of the solution columns (docs/formats.md), so that `navtool eval`
// judges a live run against the truth (`navtool mon --csv`, the end-to-end
// tests). t_s is the datagram's t_mono_s (navd's CLOCK_MONOTONIC) minus a
// clock offset: for a drive played by `navtool replay` at speed 1, the
// monotonic instant of recording time 0 (its "clock:" line), which puts the
// rows on the recording's clock, the truth's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/nav_table.h"

namespace navd::mon {

class NavTableLog {
 public:
  explicit NavTableLog(double clock_offset_s = 0.0);

  /// Adds a row for a NAV datagram with a solution; false (nothing added)
  /// for other datagrams, a NAV while aligning (null position), or a time
  /// not after the last row's.
  bool take(const nlohmann::json& datagram);

  /// Columns io::nav_columns() (yaw_deg: NAV's heading) and
  /// io::nav_sigma_columns().
  const io::NavTable& table() const { return table_; }

  /// Writes the table as CSV (io::write_table_csv), with `comment`.
  void write(const std::string& path, const std::string& comment) const;

 private:
  double offset_s_;
  io::NavTable table_;
};

}  // namespace navd::mon
