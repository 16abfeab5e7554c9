#include "runtime/run_inputs.h"

#include <algorithm>
#include <cmath>

#include "runtime/arrival_merge.h"

namespace navd::runtime {

FeedResult run_inputs(const NavdConfig& cfg, const MagneticReference* mag_ref, const RunInputs& in,
                      const RunOptions& opt, FeedSinks sinks) {
  FeedLoop loop(cfg, mag_ref, in.imu_compensated, std::move(sinks));
  VectorFifo<GpsSample> gps(in.gps);
  VectorFifo<MagSample> mag(in.mag);
  const std::int64_t until_ns =
      std::isfinite(opt.until_s) ? s_to_ns(opt.until_s) : std::numeric_limits<std::int64_t>::max();
  const std::size_t n = in.imu.size();
  const std::size_t step = std::max<std::size_t>(1, n / 100);
  for (std::size_t i = 0; i < n && in.imu[i].t_ns <= until_ns; ++i) {
    feed_in_arrival_order(in.imu[i], gps, mag, loop);
    if (opt.progress && i % step == 0) opt.progress(static_cast<double>(i) / n);
  }
  if (opt.progress) opt.progress(1.0);
  return loop.result();
}

}  // namespace navd::runtime
