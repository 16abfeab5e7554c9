// The navlog writer on real files: what it writes reads back exactly; it
// appends after the last complete record, cutting off a torn tail and saying
// so; it buffers by record time and size and writes through on request.
#include "drivers/navlog/navlog_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/navlog/navlog_test_util.h"

namespace navd::test {
namespace {

namespace nl = drv::navlog;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<OwnedRecord> read_file(const std::string& path, nl::TailState* tail = nullptr) {
  nl::NavlogReader rd = nl::NavlogReader::open(path);
  auto v = read_all(rd);
  EXPECT_EQ(rd.stats().bad_regions, 0u);
  if (tail) *tail = rd.tail();
  return v;
}

void write(nl::NavlogWriter& w, const std::vector<OwnedRecord>& records) {
  for (const OwnedRecord& r : records) w.record(r.view());
}

TEST(NavlogWriter, WritesWhatTheReaderReadsBack) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  const auto records = every_kind();
  {
    auto w = nl::NavlogWriter::create(path, test_header());
    write(*w, records);
    EXPECT_EQ(w->records_written(), records.size());
    w->close();
    EXPECT_EQ(w->size(), fs::file_size(path));
  }
  EXPECT_EQ(read_bytes(path), encode_file(test_header(), records));
}

TEST(NavlogWriter, TheDestructorFlushes) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  nl::WriterOptions opt;
  opt.flush_interval_ms = 1'000'000;
  { write(*nl::NavlogWriter::create(path, test_header(), opt), every_kind()); }
  EXPECT_EQ(read_file(path), every_kind());
}

TEST(NavlogWriter, AppendsAfterTheLastRecord) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  const auto records = every_kind();
  const std::vector<OwnedRecord> first(records.begin(), records.begin() + 4),
      second(records.begin() + 4, records.end());
  write(*nl::NavlogWriter::create(path, test_header()), first);
  {
    auto w = nl::NavlogWriter::append(path);
    EXPECT_EQ(w->header().config_toml, test_header().config_toml);
    EXPECT_EQ(w->header().created_unix_ns, test_header().created_unix_ns);
    EXPECT_EQ(w->append_report().records, first.size());
    EXPECT_FALSE(w->append_report().tail.torn);
    write(*w, second);
  }
  nl::TailState tail;
  EXPECT_EQ(read_file(path, &tail), records);
  EXPECT_FALSE(tail.torn);
  EXPECT_EQ(read_bytes(path), encode_file(test_header(), records));
}

TEST(NavlogWriter, AppendCutsOffATornTailAndReportsIt) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  const auto records = every_kind();
  std::vector<std::size_t> ends;
  auto bytes = encode_file(test_header(), {records[0], records[1], records[2]}, &ends);
  bytes.resize(ends[2] - 5);  // a crash while the third record was being written
  write_bytes(path, bytes);
  {
    auto w = nl::NavlogWriter::append(path);
    const nl::AppendReport& rep = w->append_report();
    EXPECT_EQ(rep.records, 2u);
    EXPECT_TRUE(rep.tail.torn);
    EXPECT_EQ(rep.tail.offset, ends[1]);
    EXPECT_EQ(rep.tail.bytes_lost, ends[2] - 5 - ends[1]);
    EXPECT_EQ(fs::file_size(path), ends[1]);
    write(*w, {records[3], records[4]});
  }
  nl::TailState tail;
  EXPECT_EQ(read_file(path, &tail),
            (std::vector<OwnedRecord>{records[0], records[1], records[3], records[4]}));
  EXPECT_FALSE(tail.torn);
}

TEST(NavlogWriter, AppendToAFileWithOnlyAHeader) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  nl::NavlogWriter::create(path, test_header());
  write(*nl::NavlogWriter::append(path), every_kind());
  EXPECT_EQ(read_file(path), every_kind());
}

TEST(NavlogWriter, AppendRefusesWhatIsNotANavlog) {
  TempDir dir;
  const std::string path = dir.file("gps.csv");
  write_bytes(path, {'t', '_', 's', '\n'});
  try {
    nl::NavlogWriter::append(path);
    ADD_FAILURE() << "no error";
  } catch (const nl::NavlogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": offset 0: not a navlog file"));
  }
  EXPECT_EQ(fs::file_size(path), 4u);  // left untouched
  EXPECT_THROW(nl::NavlogWriter::append(dir.file("missing.navlog")), nl::NavlogError);
}

TEST(NavlogWriter, CreateInAMissingDirectoryNamesTheFile) {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/a.navlog");
  try {
    nl::NavlogWriter::create(path, test_header());
    ADD_FAILURE() << "no error";
  } catch (const nl::NavlogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": offset 0: cannot open for writing"));
  }
}

// Records wait in the buffer until the oldest is flush_interval_ms old in
// record time, the buffer is full, or flush() is called.
TEST(NavlogWriter, FlushesByRecordTimeByFullBufferAndOnRequest) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  nl::WriterOptions opt;
  opt.flush_interval_ms = 100;
  auto w = nl::NavlogWriter::create(path, test_header(), opt);
  const std::uint64_t header = fs::file_size(path);
  EXPECT_EQ(header, w->size());
  w->record(gpio(3, 1'000'000'000, 1, true).view());
  w->record(gpio(3, 1'099'999'999, 1, true).view());
  EXPECT_EQ(fs::file_size(path), header);
  w->record(gpio(3, 1'100'000'000, 1, true).view());
  EXPECT_EQ(fs::file_size(path), w->size());
  w->record(gpio(3, 1'150'000'000, 1, true).view());
  EXPECT_LT(fs::file_size(path), w->size());
  w->flush();
  EXPECT_EQ(fs::file_size(path), w->size());

  const std::uint64_t before = fs::file_size(path);
  const OwnedRecord block = modbus(0, 1'200'000'000, 120, 0);  // 267 bytes
  for (int i = 0; i < 246; ++i) w->record(block.view());       // 65682 bytes > 64 KiB
  EXPECT_GT(fs::file_size(path), before);
  EXPECT_LT(fs::file_size(path), w->size());
}

TEST(NavlogWriter, ZeroIntervalWritesEveryRecordThrough) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  nl::WriterOptions opt;
  opt.flush_interval_ms = 0;
  opt.fsync = true;
  auto w = nl::NavlogWriter::create(path, test_header(), opt);
  for (const OwnedRecord& r : every_kind()) {
    w->record(r.view());
    EXPECT_EQ(fs::file_size(path), w->size());
  }
}

TEST(NavlogWriter, ANegativeFlushIntervalIsRefused) {
  TempDir dir;
  nl::WriterOptions opt;
  opt.flush_interval_ms = -1;
  EXPECT_THROW(nl::NavlogWriter::create(dir.file("a.navlog"), test_header(), opt),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.file("a.navlog")));
}

TEST(NavlogWriter, RecordsAboveTheBufferBypassIt) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  nl::WriterOptions opt;
  opt.buffer_bytes = 4096;
  const std::vector<OwnedRecord> records = {
      gpio(3, 1, 1, true), serial(1, 2, std::string(100'000, 'q')), gpio(3, 3, 2, false)};
  write(*nl::NavlogWriter::create(path, test_header(), opt), records);
  EXPECT_EQ(read_file(path), records);
}

TEST(NavlogWriter, ARecordAboveTheCapIsRefusedAndNothingWritten) {
  TempDir dir;
  const std::string path = dir.file("a.navlog");
  auto w = nl::NavlogWriter::create(path, test_header());
  w->record(gpio(3, 1, 1, true).view());
  const std::uint64_t size = w->size();
  EXPECT_THROW(w->record(serial(1, 2, std::string(nl::kMaxPayloadBytes + 1, 'z')).view()),
               std::invalid_argument);
  EXPECT_EQ(w->size(), size);
  w->record(gpio(3, 3, 1, false).view());
  w->close();
  EXPECT_EQ(read_file(path), (std::vector<OwnedRecord>{gpio(3, 1, 1, true), gpio(3, 3, 1, false)}));
}

}  // namespace
}  // namespace navd::test
