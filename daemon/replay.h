// `navd --replay LOG`: a recording processed as fast as it can go by the
// daemon's own filter-thread code. The navlog is decoded by the config's
// sensors (runtime::read_log_inputs), pushed into the sensor queues a slice
// at a time in arrival order, and the FilterLoop ticks after each slice; no
// device, socket or clock is involved, so two runs give the same bytes, and
// the same bytes as `navtool run --log` (which merges the same way).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "daemon/filter_loop.h"
#include "runtime/log_inputs.h"

namespace navd::daemon {

struct ReplayResult {
  runtime::FeedResult feed;
  std::uint64_t staging_drops = 0;
  std::vector<std::string> warnings;  // from decoding the recording
  std::string summary;
};

/// Throws for an unreadable recording or a config the Navigator rejects
/// (the error names the file).
ReplayResult replay_log(const NavdConfig& cfg, const MagneticReference* mag_ref,
                        const runtime::LogInputs& log, const QueueSizes& sizes, runtime::FeedSinks sinks);

}  // namespace navd::daemon
