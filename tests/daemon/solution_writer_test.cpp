// The replay's solution writer thread: the file is the one a single thread
// writes, row for row, whatever the queue's size; a write error is reported.
#include "daemon/solution_writer.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "tests/support/file_bytes.h"
#include "tests/support/temp_dir.h"

namespace navd::test {
namespace {

Solution nth(int i, const StateLayout& L) {
  Solution s;
  s.sigma = StateVector::Constant(L.n(), 1e-3 * i);
  s.t_ns = 1'000'000'000 + 5'000'000LL * i;
  s.status = i < 100 ? NavStatus::Aligning : NavStatus::Aided;
  s.position.lat_rad = 0.7 + 1e-9 * i;
  s.position.lon_rad = 0.2 - 1e-9 * i;
  s.position.h_m = 100.0 + 0.01 * i;
  s.v_n_mps = Eigen::Vector3d(0.1 * i, -0.05 * i, 0.0);
  s.sigma_r_n_m.setConstant(0.5 + 1e-3 * i);
  return s;
}

TEST(SolutionWriter, WritesTheSameBytesAsOneThreadInOrderEvenThroughAQueueOfOne) {
  TempDir dir;
  const StateLayout L{StateSelection{}};
  constexpr int kRows = 5000;
  {
    runtime::SolutionCsvWriter one(dir.file("one.csv"), L, true, "# test");
    for (int i = 0; i < kRows; ++i) one.write(nth(i, L));
    one.close();
  }
  for (const std::size_t capacity : {std::size_t{1}, std::size_t{512}}) {
    const std::string path = dir.file("threaded" + std::to_string(capacity) + ".csv");
    daemon::SolutionWriter w(std::make_unique<runtime::SolutionCsvWriter>(path, L, true, "# test"), capacity);
    for (int i = 0; i < kRows; ++i) w.write(nth(i, L));
    w.close();
    EXPECT_EQ(read_file(path), read_file(dir.file("one.csv"))) << "capacity " << capacity;
  }
}

TEST(SolutionWriter, AWriteErrorIsThrownByCloseNamingTheFile) {
  const StateLayout L{StateSelection{}};
  daemon::SolutionWriter w(std::make_unique<runtime::SolutionCsvWriter>("/dev/full", L, true, "# test"), 8);
  for (int i = 0; i < 2000; ++i) w.write(nth(i, L));
  try {
    w.close();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
}

TEST(SolutionWriter, AZeroCapacityIsRefused) {
  EXPECT_THROW(daemon::SolutionWriter(
                   std::make_unique<runtime::SolutionCsvWriter>("/dev/null", StateLayout{StateSelection{}}, false, ""), 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace navd::test
