// A file's bytes, and their FNV-1a checksum: for tests that keep the
// checksum of a whole output file, so that any change of it shows up.
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace navd::test {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace navd::test
