// The navlog format on memory buffers: every record kind round trips exactly;
// a file cut at every byte offset gives back exactly the records that were
// complete and says where it was torn; a damaged record costs only itself;
// a bad header is a clear error naming the file and the offset.
#include "drivers/navlog/navlog_format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/navlog/navlog_reader.h"
#include "tests/navlog/navlog_test_util.h"

namespace navd::test {
namespace {

namespace nl = drv::navlog;
using ::testing::HasSubstr;

nl::NavlogReader reader_of(const std::vector<std::uint8_t>& bytes) {
  return nl::NavlogReader::from_memory(bytes.data(), bytes.size(), "mem.navlog");
}

std::string header_error(const std::vector<std::uint8_t>& bytes) {
  try {
    reader_of(bytes);
  } catch (const nl::NavlogError& e) {
    return e.what();
  }
  return "no error";
}

TEST(NavlogFormat, EveryKindRoundTripsExactly) {
  const auto records = every_kind();
  const auto bytes = encode_file(test_header(), records);
  nl::NavlogReader rd = reader_of(bytes);
  EXPECT_EQ(read_all(rd), records);
  EXPECT_EQ(rd.stats().records, records.size());
  EXPECT_EQ(rd.stats().bad_regions, 0u);
  EXPECT_FALSE(rd.tail().torn);
  EXPECT_EQ(rd.tail().offset, bytes.size());
}

TEST(NavlogFormat, PayloadViewsWorkOnRecordsReadBack) {
  const std::vector<OwnedRecord> records = {
      modbus(0, 1, 120, 7), can(2, 2, 0x80000000u | 0x1abcdef, 8), gpio(3, 3, 17, false)};
  const auto bytes = encode_file(test_header(), records);
  nl::NavlogReader rd = reader_of(bytes);
  drv::RawRecord r;
  ASSERT_TRUE(rd.next(r));
  const auto m = drv::as_modbus(r);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->count, 120u);
  EXPECT_EQ(m->reg(1), 7 + 257);
  ASSERT_TRUE(rd.next(r));
  const auto c = drv::as_can(r);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->can_id, 0x80000000u | 0x1abcdef);
  EXPECT_EQ(c->length, 8);
  ASSERT_TRUE(rd.next(r));
  const auto g = drv::as_gpio(r);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->line, 17u);
  EXPECT_FALSE(g->rising);
}

TEST(NavlogFormat, HeaderRoundTrips) {
  const nl::Header h = test_header();
  const auto bytes = encode_file(h, {});
  nl::NavlogReader rd = reader_of(bytes);
  EXPECT_EQ(rd.header().version, nl::kVersion);
  EXPECT_EQ(rd.header().created_unix_ns, h.created_unix_ns);
  EXPECT_EQ(rd.header().created_monotonic_ns, h.created_monotonic_ns);
  EXPECT_EQ(rd.header().creator, h.creator);
  EXPECT_EQ(rd.header().config_toml, h.config_toml);
  EXPECT_EQ(rd.header().calibration_toml, h.calibration_toml);
  EXPECT_EQ(rd.header_bytes(), bytes.size());
  drv::RawRecord r;
  EXPECT_FALSE(rd.next(r));
  EXPECT_FALSE(rd.tail().torn);
}

TEST(NavlogFormat, RecordsLargerThanTheReadBufferRoundTrip) {
  std::vector<OwnedRecord> records = {serial(1, 1, std::string(300'000, 'x')), gpio(3, 2, 1, true),
                                      serial(1, 3, std::string(nl::kMaxPayloadBytes, 'y'))};
  records[0].bytes[1234] = 0;
  const auto bytes = encode_file(test_header(), records);
  nl::NavlogReader rd = reader_of(bytes);
  EXPECT_EQ(read_all(rd), records);
}

TEST(NavlogFormat, PayloadAboveTheCapIsRefused) {
  const OwnedRecord big = serial(1, 1, std::string(nl::kMaxPayloadBytes + 1, 'z'));
  std::uint8_t head[nl::kRecordHeaderBytes];
  EXPECT_THROW(nl::encode_record_header(big.view(), head), std::invalid_argument);
}

// Cut after every byte: the header alone is the minimum; from there on every
// record that ends before the cut comes back, and the tail is torn exactly at
// the end of the last of them.
TEST(NavlogFormat, TruncatedAtEveryOffsetRecoversTheCompleteRecords) {
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  const auto full = encode_file(test_header(), records, &ends);
  const std::size_t header_size = encode_file(test_header(), {}).size();
  for (std::size_t cut = 0; cut <= full.size(); ++cut) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    const std::vector<std::uint8_t> bytes(full.begin(), full.begin() + static_cast<long>(cut));
    if (cut < header_size) {
      const std::string err = header_error(bytes);
      EXPECT_THAT(err, HasSubstr("mem.navlog: offset "));
      EXPECT_THAT(err, cut == 0 ? HasSubstr("empty file") : HasSubstr("truncated header"));
      continue;
    }
    std::size_t complete = 0, good_end = header_size;
    while (complete < ends.size() && ends[complete] <= cut) good_end = ends[complete++];
    nl::NavlogReader rd = reader_of(bytes);
    const auto got = read_all(rd);
    ASSERT_EQ(got.size(), complete);
    EXPECT_TRUE(std::equal(got.begin(), got.end(), records.begin()));
    EXPECT_EQ(rd.stats().bad_regions, 0u);
    EXPECT_EQ(rd.tail().torn, cut != good_end);
    EXPECT_EQ(rd.tail().offset, good_end);
    EXPECT_EQ(rd.tail().bytes_lost, cut - good_end);
  }
}

// Every bit of a record in the middle flipped in turn: that record alone is
// lost, counted as one damaged stretch of exactly its size.
TEST(NavlogFormat, AFlippedBitInAMiddleRecordLosesOnlyThatRecord) {
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  const auto full = encode_file(test_header(), records, &ends);
  for (const std::size_t victim : {1, 3}) {
    const std::size_t begin = ends[victim - 1], end = ends[victim];
    auto expected = records;
    expected.erase(expected.begin() + static_cast<long>(victim));
    for (std::size_t at = begin; at < end; ++at) {
      for (int bit = 0; bit < 8; ++bit) {
        SCOPED_TRACE("byte " + std::to_string(at) + " bit " + std::to_string(bit));
        auto bytes = full;
        bytes[at] ^= static_cast<std::uint8_t>(1u << bit);
        nl::NavlogReader rd = reader_of(bytes);
        ASSERT_EQ(read_all(rd), expected);
        EXPECT_EQ(rd.stats().bad_regions, 1u);
        EXPECT_EQ(rd.stats().bytes_skipped, end - begin);
        ASSERT_EQ(rd.bad_regions().size(), 1u);
        EXPECT_EQ(rd.bad_regions()[0].offset, begin);
        EXPECT_FALSE(rd.tail().torn);
      }
    }
  }
}

TEST(NavlogFormat, AnImpossibleLengthInTheMiddleLosesOnlyThatRecord) {
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), records, &ends);
  for (std::size_t i = 0; i < 4; ++i) bytes[ends[1] + 15 + i] = 0xff;  // record 2's length
  nl::NavlogReader rd = reader_of(bytes);
  auto expected = records;
  expected.erase(expected.begin() + 2);
  EXPECT_EQ(read_all(rd), expected);
  EXPECT_EQ(rd.stats().bad_regions, 1u);
  EXPECT_FALSE(rd.tail().torn);
}

// Garbage between two records, sync words included, costs nothing but the
// garbage itself.
TEST(NavlogFormat, GarbageBetweenRecordsIsSkippedAndCounted) {
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), records, &ends);
  const std::vector<std::uint8_t> junk = {0xEB, 0x90, 0x4E, 0x4C, 0x01, 0x00,
                                          0x09, 0xEB, 0xEB, 0x90, 0x00};
  bytes.insert(bytes.begin() + static_cast<long>(ends[4]), junk.begin(), junk.end());
  nl::NavlogReader rd = reader_of(bytes);
  EXPECT_EQ(read_all(rd), records);
  EXPECT_EQ(rd.stats().bad_regions, 1u);
  EXPECT_EQ(rd.stats().bytes_skipped, junk.size());
  EXPECT_EQ(rd.bad_regions()[0].offset, ends[4]);
}

// A damaged last record cannot be told from one torn by a crash: both are the
// torn tail, and the records before it all come back.
TEST(NavlogFormat, ADamagedLastRecordIsTheTornTail) {
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), records, &ends);
  bytes[bytes.size() - 1] ^= 0x10;
  nl::NavlogReader rd = reader_of(bytes);
  const auto got = read_all(rd);
  EXPECT_EQ(got, std::vector<OwnedRecord>(records.begin(), records.end() - 1));
  EXPECT_TRUE(rd.tail().torn);
  EXPECT_EQ(rd.tail().offset, ends[ends.size() - 2]);
  EXPECT_EQ(rd.tail().bytes_lost, bytes.size() - ends[ends.size() - 2]);
}

TEST(NavlogFormat, WrongMagicIsAClearError) {
  auto bytes = encode_file(test_header(), every_kind());
  bytes[0] = 'X';
  EXPECT_THAT(header_error(bytes), HasSubstr("mem.navlog: offset 0: not a navlog file"));
  const std::vector<std::uint8_t> csv = {'t', '_', 's', ',', 'l', 'a', 't', '\n'};
  EXPECT_THAT(header_error(csv), HasSubstr("not a navlog file"));
}

TEST(NavlogFormat, WrongVersionIsAClearError) {
  auto bytes = encode_file(test_header(), every_kind());
  bytes[6] = 2;
  EXPECT_THAT(header_error(bytes),
              HasSubstr("mem.navlog: offset 6: navlog format version 2 is not supported "
                        "(this navd reads version 1)"));
}

TEST(NavlogFormat, DamagedHeaderIsAClearError) {
  const nl::Header h = test_header();
  const std::size_t fixed = 28 + h.creator.size() + 4;
  auto creator = encode_file(h, {});
  creator[30] ^= 1;
  EXPECT_THAT(header_error(creator), HasSubstr("offset 0: header CRC mismatch"));
  auto config = encode_file(h, {});
  config[fixed + 6] ^= 1;
  EXPECT_THAT(header_error(config),
              HasSubstr("offset " + std::to_string(fixed) + ": config block CRC mismatch"));
  auto calibration = encode_file(h, {});
  calibration[calibration.size() - 6] ^= 1;
  EXPECT_THAT(header_error(calibration), HasSubstr("calibration block CRC mismatch"));
}

}  // namespace
}  // namespace navd::test
