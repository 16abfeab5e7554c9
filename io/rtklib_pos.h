// RTKLIB's solution files (.pos, rnx2rtkp / RTKPOST / RTKNAVI output with
// out-solformat=llh) as GNSS input (docs/formats.md, "RTKLIB .pos"):
//   % header lines, the last of them naming the columns;
//   time: "yyyy/mm/dd hh:mm:ss.sss" or "week tow", in GPST or UTC (the
//   header's first name says which);
//   latitude(deg) longitude(deg) height(m) Q ns sdn sde sdu sdne sdeu sdun
//   age ratio [vn ve vu sdvn sdve sdvu sdvne sdveu sdvun].
// Times become ns since the GPS epoch (1980-01-06) on the GPS time scale.
// Q: 1 fix -> RtkFixed, 2 float -> RtkFloat, 3 SBAS and 4 DGPS ->
// Differential, 5 single -> Single, 6 PPP -> Differential; other values skip
// the row. The covariances are RTKLIB's signed square roots (sdne = sign(c)
// sqrt|c|); GpsSample carries per-axis sigmas, so each sigma is widened to
// the row sum sqrt(sum_j |c_ij|) of the full covariance, a diagonal that
// bounds it (its difference with the full matrix is diagonally dominant).
// The velocity (vn ve vu, up turned to down) and its largest bounded sigma
// are used when the columns are there and the row's values are finite.
// Reference: RTKLIB 2.4.3 manual, appendix B.1 (solution file format).
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/read_report.h"

namespace navd::io {

ReadResult<std::vector<GpsSample>> read_rtklib_pos(const std::string& path);

/// GPS ns since 1980-01-06 of a GPST calendar date and time.
std::int64_t gpst_calendar_to_gps_ns(int year, int month, int day, int hour, int minute, double second);

}  // namespace navd::io
