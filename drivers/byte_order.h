// Little-endian field access for every binary format navd reads and writes
// (UBX, NovAtel, the raw-record payloads, navlog, the ADC card's and the
// fluxgate's CAN frames), by memcpy so unaligned fields are safe.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace navd::drv {

template <class T>
T get_le(const std::uint8_t* p) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "big-endian hosts need swapping");
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
void store_le(T v, std::uint8_t* p) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "big-endian hosts need swapping");
  std::memcpy(p, &v, sizeof v);
}

template <class T>
void put_le(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t b[sizeof v];
  store_le(v, b);
  out.insert(out.end(), b, b + sizeof v);
}

}  // namespace navd::drv
