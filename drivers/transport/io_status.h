// What one poll (or write) step of a transport came to. Errors while running
// never throw: they come back as one of these, are counted in the stream's
// health, and a lost device is reopened on the reconnect backoff.
#pragma once

namespace navd::drv {

enum class IoStatus {
  Ok,            // records went to the sink (poll), every byte went out (write)
  Timeout,       // the timeout passed with nothing read (or not everything written)
  Disconnected,  // the device went away in this step: counted, reopening follows the backoff
  Down,          // still away: the next reopen is not due yet, or it failed again
  Closed,        // not opened, or close() was called: nothing is attempted
};

inline const char* to_string(IoStatus s) {
  switch (s) {
    case IoStatus::Ok: return "ok";
    case IoStatus::Timeout: return "timeout";
    case IoStatus::Disconnected: return "disconnected";
    case IoStatus::Down: return "down";
    case IoStatus::Closed: return "closed";
  }
  return "?";
}

}  // namespace navd::drv
