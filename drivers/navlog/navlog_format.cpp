#include "drivers/navlog/navlog_format.h"

#include <zlib.h>

#include <cstring>

namespace navd::drv::navlog {
namespace {

constexpr std::size_t kFixedBytes = 28;  // magic .. creator length
constexpr std::size_t kCrcBytes = 4;

std::uint16_t get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(get16(p)) | static_cast<std::uint32_t>(get16(p + 2)) << 16;
}
std::uint64_t get64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(get32(p)) | static_cast<std::uint64_t>(get32(p + 4)) << 32;
}
void put16(std::uint16_t v, std::uint8_t* p) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(std::uint32_t v, std::uint8_t* p) {
  put16(static_cast<std::uint16_t>(v), p);
  put16(static_cast<std::uint16_t>(v >> 16), p + 2);
}
void put64(std::uint64_t v, std::uint8_t* p) {
  put32(static_cast<std::uint32_t>(v), p);
  put32(static_cast<std::uint32_t>(v >> 32), p + 4);
}

std::uint32_t crc(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
  // zlib's crc32() returns 0 for a null buffer (its initialiser), and an
  // empty payload's data may be null.
  if (n == 0) return c;
  // zlib takes uInt lengths; every length here is capped far below 4 GiB.
  return static_cast<std::uint32_t>(crc32(c, p, static_cast<uInt>(n)));
}

void append_block(const std::string& text, std::vector<std::uint8_t>& out) {
  const std::size_t at = out.size();
  out.resize(at + 4 + text.size() + kCrcBytes);
  put32(static_cast<std::uint32_t>(text.size()), out.data() + at);
  std::memcpy(out.data() + at + 4, text.data(), text.size());
  put32(crc(0, out.data() + at, 4 + text.size()), out.data() + at + 4 + text.size());
}

HeaderParse bad(std::size_t offset, std::string why) {
  HeaderParse p;
  p.status = HeaderParse::Bad;
  p.bad_offset = offset;
  p.why = std::move(why);
  return p;
}

HeaderParse need(std::size_t n) {
  HeaderParse p;
  p.size = n;
  return p;
}

// Parses the text block at data[at]; on success advances `at` past it.
HeaderParse parse_block(const std::uint8_t* data, std::size_t size, std::size_t& at,
                        const char* name, std::string& text) {
  if (size < at + 4) return need(at + 4);
  const std::size_t len = get32(data + at);
  if (len > kMaxTextBytes)
    return bad(at, std::string(name) + " block length " + std::to_string(len) + " exceeds " +
                       std::to_string(kMaxTextBytes) + " bytes (damaged header)");
  const std::size_t end = at + 4 + len + kCrcBytes;
  if (size < end) return need(end);
  if (crc(0, data + at, 4 + len) != get32(data + at + 4 + len))
    return bad(at, std::string(name) + " block CRC mismatch (damaged header)");
  text.assign(reinterpret_cast<const char*>(data + at + 4), len);
  at = end;
  HeaderParse ok;
  ok.status = HeaderParse::Ok;
  return ok;
}

}  // namespace

NavlogError::NavlogError(const std::string& file, std::uint64_t offset, const std::string& why)
    : std::runtime_error(file + ": offset " + std::to_string(offset) + ": " + why),
      offset_(offset) {}

void encode_header(const Header& h, std::vector<std::uint8_t>& out) {
  if (h.creator.size() > kMaxCreatorBytes)
    throw std::invalid_argument("navlog creator text longer than " +
                                std::to_string(kMaxCreatorBytes) + " bytes");
  if (h.config_toml.size() > kMaxTextBytes || h.calibration_toml.size() > kMaxTextBytes)
    throw std::invalid_argument("navlog config or calibration text longer than " +
                                std::to_string(kMaxTextBytes) + " bytes");
  out.assign(kFixedBytes + h.creator.size() + kCrcBytes, 0);
  std::uint8_t* p = out.data();
  std::memcpy(p, kMagic, sizeof kMagic);
  put16(kVersion, p + 6);
  put64(static_cast<std::uint64_t>(h.created_unix_ns), p + 8);
  put64(static_cast<std::uint64_t>(h.created_monotonic_ns), p + 16);
  put32(static_cast<std::uint32_t>(h.creator.size()), p + 24);
  std::memcpy(p + kFixedBytes, h.creator.data(), h.creator.size());
  put32(crc(0, p, kFixedBytes + h.creator.size()), p + kFixedBytes + h.creator.size());
  append_block(h.config_toml, out);
  append_block(h.calibration_toml, out);
}

HeaderParse parse_header(const std::uint8_t* data, std::size_t size, Header& out) {
  const std::size_t magic_seen = std::min(size, sizeof kMagic);
  if (std::memcmp(data, kMagic, magic_seen) != 0)
    return bad(0, "not a navlog file (the magic is not \"NAVLOG\")");
  if (size < kFixedBytes) return need(kFixedBytes);
  const std::uint16_t version = get16(data + 6);
  if (version != kVersion)
    return bad(6, "navlog format version " + std::to_string(version) +
                      " is not supported (this navd reads version " + std::to_string(kVersion) +
                      ")");
  const std::size_t creator_len = get32(data + 24);
  if (creator_len > kMaxCreatorBytes)
    return bad(24, "creator length " + std::to_string(creator_len) + " exceeds " +
                       std::to_string(kMaxCreatorBytes) + " bytes (damaged header)");
  std::size_t at = kFixedBytes + creator_len;
  if (size < at + kCrcBytes) return need(at + kCrcBytes);
  if (crc(0, data, at) != get32(data + at)) return bad(0, "header CRC mismatch (damaged header)");
  out.version = version;
  out.created_unix_ns = static_cast<std::int64_t>(get64(data + 8));
  out.created_monotonic_ns = static_cast<std::int64_t>(get64(data + 16));
  out.creator.assign(reinterpret_cast<const char*>(data + kFixedBytes), creator_len);
  at += kCrcBytes;
  for (auto [name, text] : {std::pair<const char*, std::string*>{"config", &out.config_toml},
                            {"calibration", &out.calibration_toml}}) {
    HeaderParse p = parse_block(data, size, at, name, *text);
    if (p.status != HeaderParse::Ok) return p;
  }
  HeaderParse ok;
  ok.status = HeaderParse::Ok;
  ok.size = at;
  return ok;
}

void encode_record_header(const RawRecord& r, std::uint8_t* out) {
  if (r.size > kMaxPayloadBytes)
    throw std::invalid_argument("navlog: a record of stream " + std::to_string(r.stream) + " has " +
                                std::to_string(r.size) + " payload bytes, above the cap of " +
                                std::to_string(kMaxPayloadBytes));
  std::memcpy(out, kSync, sizeof kSync);
  put16(r.stream, out + 4);
  out[6] = static_cast<std::uint8_t>(r.kind);
  put64(static_cast<std::uint64_t>(r.t_ns), out + 7);
  put32(static_cast<std::uint32_t>(r.size), out + 15);
}

std::uint32_t record_crc(const std::uint8_t* header, const std::uint8_t* payload,
                         std::size_t size) {
  return crc(crc(0, header, kRecordHeaderBytes), payload, size);
}

void put_crc(std::uint32_t c, std::uint8_t* out) { put32(c, out); }

void encode_record(const RawRecord& r, std::uint8_t* out) {
  encode_record_header(r, out);
  if (r.size > 0) std::memcpy(out + kRecordHeaderBytes, r.data, r.size);
  put32(record_crc(out, r.data, r.size), out + kRecordHeaderBytes + r.size);
}

RecordStatus check_record(const std::uint8_t* data, std::size_t size, RawRecord& out,
                          std::size_t& total) {
  if (std::memcmp(data, kSync, std::min(size, sizeof kSync)) != 0) return RecordStatus::Bad;
  total = kRecordHeaderBytes;
  if (size < kRecordHeaderBytes) return RecordStatus::NeedMore;
  const std::uint8_t kind = data[6];
  if (kind < static_cast<std::uint8_t>(RecordKind::SerialBytes) ||
      kind > static_cast<std::uint8_t>(RecordKind::GpioEdge))
    return RecordStatus::Bad;
  const std::size_t len = get32(data + 15);
  if (len > kMaxPayloadBytes) return RecordStatus::Bad;
  total = kRecordOverheadBytes + len;
  if (size < total) return RecordStatus::NeedMore;
  const std::uint8_t* payload = data + kRecordHeaderBytes;
  if (record_crc(data, payload, len) != get32(payload + len)) return RecordStatus::Bad;
  out.stream = get16(data + 4);
  out.kind = static_cast<RecordKind>(kind);
  out.t_ns = static_cast<std::int64_t>(get64(data + 7));
  out.data = payload;
  out.size = len;
  return RecordStatus::Ok;
}

std::string kind_name(RecordKind k) {
  switch (k) {
    case RecordKind::SerialBytes:
      return "serial";
    case RecordKind::ModbusRegisters:
      return "modbus";
    case RecordKind::CanFrame:
      return "can";
    case RecordKind::GpioEdge:
      return "gpio";
  }
  return "kind" + std::to_string(static_cast<int>(k));
}

}  // namespace navd::drv::navlog
