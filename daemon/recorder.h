// The recorder thread ([recording], docs/daemon.md): drains every driver
// thread's RecordQueue into navlog files (drivers/navlog) in the configured
// directory, so that any drive can be replayed (`navd --replay`). Files are
// flushed every flush_interval_s and rotated at max_file_bytes or
// max_file_s; before each flush the free space of the directory's file
// system is checked, and below min_free_bytes recording stops (state
// "stopped_disk_full", the file closed) until the space is back; navigation
// goes on either way. A write error stops recording too ("failed"). The
// driver threads never wait for it: what does not fit a queue is dropped
// and counted.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "config/daemon_config.h"
#include "daemon/record_queue.h"
#include "drivers/navlog/navlog_writer.h"
#include "runtime/status_report.h"

namespace navd::daemon {

enum class RecorderState : int { Off, Recording, StoppedDiskFull, Failed };
const char* recorder_state_name(RecorderState s);

class Recorder {
 public:
  /// header: what each file's header carries (the config and calibration in
  /// force). The queues must outlive the recorder.
  Recorder(const RecordingConfig& c, drv::navlog::Header header, std::vector<RecordQueue*> queues);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Opens the first file and starts the thread (when recording is on),
  /// with its real-time settings.
  void start(const ThreadSettings& settings);
  /// Drains what is queued, flushes and closes the file, joins the thread.
  void stop();

  /// The STATUS "recorder" object; from any thread, does not allocate.
  void fill(runtime::RecorderStatus& s) const;
  RecorderState state() const { return static_cast<RecorderState>(state_.load()); }

 private:
  void run();
  bool drain();
  void housekeeping(std::int64_t now_ns);
  void open_file(std::int64_t now_ns);
  void close_file();
  void stop_for_disk();
  void fail(const std::exception& e);
  void set_state(RecorderState s);
  std::uint64_t free_bytes() const;

  const RecordingConfig cfg_;
  drv::navlog::Header header_;
  std::vector<RecordQueue*> queues_;
  std::unique_ptr<drv::navlog::NavlogWriter> writer_;
  std::vector<std::uint8_t> payload_;
  std::int64_t file_opened_ns_ = 0, next_check_ns_ = 0;
  std::uint64_t bytes_closed_ = 0;  // bytes of the files closed so far
  int sequence_ = 0;

  // Read by fill() from the filter thread.
  std::atomic<int> state_{static_cast<int>(RecorderState::Off)};
  std::atomic<std::uint64_t> bytes_{0}, rotations_{0}, discarded_{0};
  char files_[2][256] = {};  // the current file's name in files_[file_slot_]
  std::atomic<int> file_slot_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace navd::daemon
