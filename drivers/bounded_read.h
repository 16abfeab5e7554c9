// Reading a whole set-up file (config, calibration) into memory with a cap:
// a file that is too large, or endless (/dev/zero, a pipe), is refused after
// reading at most the cap plus one chunk, so a hostile path cannot make navd
// allocate without bound (issue 14, section 5; docs/reliability.md).
#pragma once

#include <cstddef>
#include <string>

namespace navd::drv {

/// Reads the file at `path` into `text`. False with `why` (for the caller's
/// error naming the file) when it cannot be opened or read, or holds more
/// than max_bytes: "larger than the N-byte limit of a WHAT file".
bool read_bounded(const std::string& path, std::size_t max_bytes, const char* what,
                  std::string& text, std::string& why);

}  // namespace navd::drv
