#include "drivers/bounded_read.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace navd::drv {

bool read_bounded(const std::string& path, std::size_t max_bytes, const char* what,
                  std::string& text, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  text.clear();
  char chunk[64 * 1024];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      text.clear();
      text.shrink_to_fit();
      why = "larger than the " + std::to_string(max_bytes) + "-byte limit of a " + what + " file";
      return false;
    }
  }
  if (in.bad()) {
    why = std::string("cannot read: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace navd::drv
