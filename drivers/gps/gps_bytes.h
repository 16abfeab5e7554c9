// Little-endian field access for the binary GPS protocols (UBX and NovAtel
// are both little-endian), by memcpy so unaligned payloads are safe.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace navd::drv::gps {

template <class T>
T get_le(const std::uint8_t* p) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "big-endian hosts need swapping");
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
void put_le(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.insert(out.end(), b, b + sizeof v);
}

}  // namespace navd::drv::gps
