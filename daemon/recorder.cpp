#include "daemon/recorder.h"

#include <sys/statvfs.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>

#include "core/time.h"
#include "daemon/log.h"
#include "daemon/realtime.h"
#include "drivers/transport/clock.h"

namespace navd::daemon {

const char* recorder_state_name(RecorderState s) {
  switch (s) {
    case RecorderState::Off: return "off";
    case RecorderState::Recording: return "recording";
    case RecorderState::StoppedDiskFull: return "stopped_disk_full";
    case RecorderState::Failed: return "failed";
  }
  return "off";
}

namespace {
// Recording resumes once the free space is this much above the threshold,
// so that it does not start and stop on every flush at the edge.
constexpr std::uint64_t kResumeMargin_bytes = 1u << 20;
constexpr auto kIdle = std::chrono::milliseconds(10);
}  // namespace

Recorder::Recorder(const RecordingConfig& c, drv::navlog::Header header, std::vector<RecordQueue*> queues)
    : cfg_(c), header_(std::move(header)), queues_(std::move(queues)) {}

Recorder::~Recorder() { stop(); }

void Recorder::start(const ThreadSettings& settings) {
  if (!cfg_.enabled) return;
  open_file(drv::monotonic_ns());
  thread_ = std::thread([this] { run(); });
  apply_thread_settings(thread_.native_handle(), "navd-recorder", settings);
}

void Recorder::stop() {
  stop_ = true;
  if (!thread_.joinable()) return;
  thread_.join();
  drain();
  close_file();
}

void Recorder::fill(runtime::RecorderStatus& s) const {
  s.state = recorder_state_name(state());
  std::memcpy(s.file, files_[file_slot_.load(std::memory_order_acquire)], sizeof s.file);
  s.bytes = static_cast<std::int64_t>(bytes_.load(std::memory_order_relaxed));
  std::uint64_t drops = discarded_.load(std::memory_order_relaxed);
  for (const RecordQueue* q : queues_) drops += q->drops();
  s.drops = static_cast<std::int64_t>(drops);
  s.rotations = static_cast<std::int64_t>(rotations_.load(std::memory_order_relaxed));
}

void Recorder::set_state(RecorderState s) { state_.store(static_cast<int>(s), std::memory_order_relaxed); }

std::uint64_t Recorder::free_bytes() const {
  struct statvfs v {};
  if (statvfs(cfg_.directory.c_str(), &v) != 0) return 0;
  return static_cast<std::uint64_t>(v.f_bavail) * v.f_frsize;
}

void Recorder::open_file(std::int64_t now_ns) {
  if (free_bytes() < static_cast<std::uint64_t>(cfg_.min_free_bytes)) {
    if (state() != RecorderState::StoppedDiskFull) stop_for_disk();
    return;
  }
  // The wall clock only names the file; the records carry monotonic time.
  const std::time_t wall = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&wall, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  char name[64];
  std::snprintf(name, sizeof name, "/navd-%s-%03d.navlog", stamp, sequence_++);
  const std::string path = cfg_.directory + name;
  try {
    drv::navlog::WriterOptions opt;
    opt.flush_interval_ms = static_cast<std::int64_t>(cfg_.flush_interval_s * 1000.0);
    header_.created_unix_ns = drv::navlog::make_header("", "", "").created_unix_ns;
    header_.created_monotonic_ns = now_ns;
    writer_ = drv::navlog::NavlogWriter::create(path, header_, opt);
  } catch (const std::exception& e) {
    fail(e);
    return;
  }
  const int slot = 1 - file_slot_.load(std::memory_order_relaxed);
  std::snprintf(files_[slot], sizeof files_[slot], "%s", path.c_str());
  file_slot_.store(slot, std::memory_order_release);
  file_opened_ns_ = now_ns;
  set_state(RecorderState::Recording);
  log(Priority::Info, "recording to " + path);
}

void Recorder::stop_for_disk() {
  log(Priority::Warning, "recording: less than " + std::to_string(cfg_.min_free_bytes) + " bytes free in " +
                             cfg_.directory + "; recording stopped, navigation goes on");
  close_file();
  set_state(RecorderState::StoppedDiskFull);
}

void Recorder::fail(const std::exception& e) {
  log(Priority::Warning, std::string("recording: ") + e.what() + "; recording stopped, navigation goes on");
  // The writer's destructor would try the failed write again.
  if (writer_) bytes_closed_ += writer_->size();
  writer_.reset();
  set_state(RecorderState::Failed);
}

void Recorder::close_file() {
  if (!writer_) return;
  try {
    writer_->close();
  } catch (const std::exception& e) {
    log(Priority::Warning, std::string("recording: ") + e.what());
    set_state(RecorderState::Failed);
  }
  bytes_closed_ += writer_->size();
  bytes_ = bytes_closed_;
  writer_.reset();
}

bool Recorder::drain() {
  bool any = false;
  drv::RawRecord r;
  for (RecordQueue* q : queues_) {
    while (q->pop(r, payload_)) {
      any = true;
      if (!writer_) {
        discarded_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      try {
        writer_->record(r);
      } catch (const std::exception& e) {
        fail(e);
      }
    }
  }
  if (writer_) bytes_ = bytes_closed_ + writer_->size();
  return any;
}

void Recorder::housekeeping(std::int64_t now_ns) {
  const std::uint64_t free = free_bytes();
  const RecorderState s = state();
  if (s == RecorderState::Recording && free < static_cast<std::uint64_t>(cfg_.min_free_bytes)) {
    stop_for_disk();
    return;
  }
  if (s == RecorderState::StoppedDiskFull &&
      free >= static_cast<std::uint64_t>(cfg_.min_free_bytes) + kResumeMargin_bytes) {
    open_file(now_ns);
    return;
  }
  if (!writer_) return;
  const bool too_big = writer_->size() >= static_cast<std::uint64_t>(cfg_.max_file_bytes);
  const bool too_old = now_ns - file_opened_ns_ >= s_to_ns(cfg_.max_file_s);
  if (too_big || too_old) {
    close_file();
    rotations_.fetch_add(1, std::memory_order_relaxed);
    open_file(now_ns);
    return;
  }
  try {
    writer_->flush();
  } catch (const std::exception& e) {
    fail(e);
  }
}

void Recorder::run() {
  const std::int64_t interval = s_to_ns(cfg_.flush_interval_s);
  next_check_ns_ = drv::monotonic_ns() + interval;
  while (!stop_) {
    const bool any = drain();
    const std::int64_t now = drv::monotonic_ns();
    if (now >= next_check_ns_) {
      housekeeping(now);
      next_check_ns_ = now + interval;
    }
    if (!any) std::this_thread::sleep_for(kIdle);
  }
}

}  // namespace navd::daemon
