// The navlog byte layout (docs/navlog.md is the contract): a file header with
// the configuration and calibration in force, then records that each store one
// RawRecord exactly, framed by a sync word and closed by a CRC-32 (zlib). Pure
// encoding and checking on memory; files are handled by the reader and writer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/raw_record.h"

namespace navd::drv::navlog {

inline constexpr std::uint8_t kMagic[6] = {'N', 'A', 'V', 'L', 'O', 'G'};
inline constexpr std::uint16_t kVersion = 1;
// 0xEB90 is the classic telemetry frame sync (long runs of alternating and
// repeated bits are rare in sensor data); "NL" for navlog.
inline constexpr std::uint8_t kSync[4] = {0xEB, 0x90, 0x4E, 0x4C};

inline constexpr std::size_t kRecordHeaderBytes = 19;  // sync, stream, kind, t_ns, length
inline constexpr std::size_t kRecordCrcBytes = 4;
inline constexpr std::size_t kRecordOverheadBytes = kRecordHeaderBytes + kRecordCrcBytes;
// Far above any transport read (Modbus 254 bytes, CAN FD 70, a serial read a
// few KiB); a larger length field is damage, not data.
inline constexpr std::size_t kMaxPayloadBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxTextBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxCreatorBytes = 1024;

struct Header {
  std::uint16_t version = kVersion;       // as read: the file's format version
  std::int64_t created_unix_ns = 0;       // CLOCK_REALTIME when the file was created
  std::int64_t created_monotonic_ns = 0;  // CLOCK_MONOTONIC at the same instant
  std::string creator;                    // program and version, e.g. "navtool sim 0.1.0"
  std::string config_toml;                // the navd config (devices and channels)
  std::string calibration_toml;           // the calibration file in force
};

/// An unreadable navlog; what() is "FILE: offset N: why".
class NavlogError : public std::runtime_error {
 public:
  NavlogError(const std::string& file, std::uint64_t offset, const std::string& why);
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

/// Appends the encoded header to `out` (cleared first). Throws
/// std::invalid_argument when a text exceeds kMaxTextBytes or the creator
/// kMaxCreatorBytes.
void encode_header(const Header& h, std::vector<std::uint8_t>& out);

struct HeaderParse {
  enum Status { Ok, NeedMore, Bad } status = NeedMore;
  std::size_t size = 0;        // Ok: header bytes; NeedMore: bytes needed to go on
  std::size_t bad_offset = 0;  // Bad: where, from the start of the file
  std::string why;             // Bad: what is wrong, for NavlogError
};

/// Parses the header at the start of data[0, size). NeedMore asks for at
/// least `size` bytes (a caller at end of file has a truncated header).
/// Checks magic, then version, then every CRC.
HeaderParse parse_header(const std::uint8_t* data, std::size_t size, Header& out);

/// Bytes of r's record in the file.
inline std::size_t encoded_size(const RawRecord& r) { return kRecordOverheadBytes + r.size; }

/// Writes the kRecordHeaderBytes header of r's record to out. Throws
/// std::invalid_argument when r.size exceeds kMaxPayloadBytes.
void encode_record_header(const RawRecord& r, std::uint8_t* out);

/// CRC-32 (zlib) over a record's header and payload.
std::uint32_t record_crc(const std::uint8_t* header, const std::uint8_t* payload, std::size_t size);

/// Writes r's whole record (encoded_size(r) bytes) to out.
void encode_record(const RawRecord& r, std::uint8_t* out);

/// Writes the little-endian CRC trailer.
void put_crc(std::uint32_t crc, std::uint8_t* out);

enum class RecordStatus { Ok, NeedMore, Bad };

/// Checks the record that should begin at data[0], with `size` bytes there.
/// Ok: complete and verified, `out` views data (payload not copied), `total`
/// is its size in bytes. NeedMore: `total` bytes are needed to decide. Bad:
/// wrong sync, unknown kind, length above kMaxPayloadBytes or CRC mismatch.
RecordStatus check_record(const std::uint8_t* data, std::size_t size, RawRecord& out,
                          std::size_t& total);

/// "serial", "modbus", "can", "gpio"; "kind7" for others.
std::string kind_name(RecordKind k);

}  // namespace navd::drv::navlog
