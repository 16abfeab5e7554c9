// The real-time settings of [threads] (docs/config.md) applied to navd's
// threads: a name (seen in top -H, ps -L and /proc/PID/task/TID/comm),
// SCHED_FIFO at the configured priority, the CPU affinity, and mlockall for
// the process. What the system refuses (EPERM without CAP_SYS_NICE or
// RLIMIT_RTPRIO, EINVAL for a CPU that does not exist, ENOMEM beyond
// RLIMIT_MEMLOCK) is logged once, at priority warning, and navd goes on
// with the normal setting: a vehicle without real-time rights still
// navigates.
#pragma once

#include <pthread.h>

#include <cstddef>
#include <string>

#include "config/daemon_config.h"

namespace navd::daemon {

/// Names `thread` (up to 15 characters) and applies `s`; returns how many
/// settings the system refused (each logged once). Called by the thread that
/// started `thread`, so the thread itself never logs.
int apply_thread_settings(pthread_t thread, const std::string& name, const ThreadSettings& s);

/// Stack of each thread started after lock_memory(true): the filter thread
/// touches about 150 KiB of its stack (the Rss of its stack mapping in
/// /proc/PID/smaps after a live run; it crashes on 128 KiB).
constexpr std::size_t kLockedThreadStack_bytes = 1024 * 1024;

/// mlockall(MCL_CURRENT | MCL_FUTURE) when asked, with the threads started
/// after it on stacks of kLockedThreadStack_bytes; a refusal is logged.
/// Returns false when refused.
bool lock_memory(bool wanted);

}  // namespace navd::daemon
