#include "drivers/navlog/navlog_format.h"

#include "drivers/byte_order.h"

#include <zlib.h>

#include <cstring>

namespace navd::drv::navlog {
namespace {

constexpr std::size_t kFixedBytes = 28;  // magic .. creator length
constexpr std::size_t kCrcBytes = 4;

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
  store_le<std::uint32_t>(static_cast<std::uint32_t>(text.size()), out.data() + at);
  std::memcpy(out.data() + at + 4, text.data(), text.size());
  store_le<std::uint32_t>(crc(0, out.data() + at, 4 + text.size()),
                          out.data() + at + 4 + text.size());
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
  const std::size_t len = get_le<std::uint32_t>(data + at);
  if (len > kMaxTextBytes)
    return bad(at, std::string(name) + " block length " + std::to_string(len) + " exceeds " +
                       std::to_string(kMaxTextBytes) + " bytes (damaged header)");
  const std::size_t end = at + 4 + len + kCrcBytes;
  if (size < end) return need(end);
  if (crc(0, data + at, 4 + len) != get_le<std::uint32_t>(data + at + 4 + len))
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
  store_le<std::uint16_t>(kVersion, p + 6);
  store_le<std::uint64_t>(static_cast<std::uint64_t>(h.created_unix_ns), p + 8);
  store_le<std::uint64_t>(static_cast<std::uint64_t>(h.created_monotonic_ns), p + 16);
  store_le<std::uint32_t>(static_cast<std::uint32_t>(h.creator.size()), p + 24);
  std::memcpy(p + kFixedBytes, h.creator.data(), h.creator.size());
  const std::size_t end = kFixedBytes + h.creator.size();
  store_le<std::uint32_t>(crc(0, p, end), p + end);
  append_block(h.config_toml, out);
  append_block(h.calibration_toml, out);
}

HeaderParse parse_header(const std::uint8_t* data, std::size_t size, Header& out) {
  const std::size_t magic_seen = std::min(size, sizeof kMagic);
  if (std::memcmp(data, kMagic, magic_seen) != 0)
    return bad(0, "not a navlog file (the magic is not \"NAVLOG\")");
  if (size < kFixedBytes) return need(kFixedBytes);
  const std::uint16_t version = get_le<std::uint16_t>(data + 6);
  if (version != kVersion)
    return bad(6, "navlog format version " + std::to_string(version) +
                      " is not supported (this navd reads version " + std::to_string(kVersion) +
                      ")");
  const std::size_t creator_len = get_le<std::uint32_t>(data + 24);
  if (creator_len > kMaxCreatorBytes)
    return bad(24, "creator length " + std::to_string(creator_len) + " exceeds " +
                       std::to_string(kMaxCreatorBytes) + " bytes (damaged header)");
  std::size_t at = kFixedBytes + creator_len;
  if (size < at + kCrcBytes) return need(at + kCrcBytes);
  if (crc(0, data, at) != get_le<std::uint32_t>(data + at))
    return bad(0, "header CRC mismatch (damaged header)");
  out.version = version;
  out.created_unix_ns = static_cast<std::int64_t>(get_le<std::uint64_t>(data + 8));
  out.created_monotonic_ns = static_cast<std::int64_t>(get_le<std::uint64_t>(data + 16));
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
  store_le<std::uint16_t>(r.stream, out + 4);
  out[6] = static_cast<std::uint8_t>(r.kind);
  store_le<std::uint64_t>(static_cast<std::uint64_t>(r.t_ns), out + 7);
  store_le<std::uint32_t>(static_cast<std::uint32_t>(r.size), out + 15);
}

std::uint32_t record_crc(const std::uint8_t* header, const std::uint8_t* payload,
                         std::size_t size) {
  return crc(crc(0, header, kRecordHeaderBytes), payload, size);
}

void put_crc(std::uint32_t c, std::uint8_t* out) { store_le<std::uint32_t>(c, out); }

void encode_record(const RawRecord& r, std::uint8_t* out) {
  encode_record_header(r, out);
  if (r.size > 0) std::memcpy(out + kRecordHeaderBytes, r.data, r.size);
  store_le<std::uint32_t>(record_crc(out, r.data, r.size), out + kRecordHeaderBytes + r.size);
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
  const std::size_t len = get_le<std::uint32_t>(data + 15);
  if (len > kMaxPayloadBytes) return RecordStatus::Bad;
  total = kRecordOverheadBytes + len;
  if (size < total) return RecordStatus::NeedMore;
  const std::uint8_t* payload = data + kRecordHeaderBytes;
  if (record_crc(data, payload, len) != get_le<std::uint32_t>(payload + len))
    return RecordStatus::Bad;
  out.stream = get_le<std::uint16_t>(data + 4);
  out.kind = static_cast<RecordKind>(kind);
  out.t_ns = static_cast<std::int64_t>(get_le<std::uint64_t>(data + 7));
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
