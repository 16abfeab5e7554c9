// A run is a deterministic function of its inputs (filter/navigator.h): the
// solution file of a fixed simulated drive has a known checksum, kept here.
// A change of the filter's arithmetic changes it on purpose; update the
// value then, and say why in the commit.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <unistd.h>

#include "io/nav_csv.h"
#include "tests/accuracy/drive.h"
#include "tests/support/file_bytes.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

constexpr std::uint64_t kVan120sSolutionFnv1a = 0xfef04d577a480a31;

TEST(Determinism, TheVanDrivesSolutionFileHasItsKnownChecksum) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1, 120.0);
  const Drive d = run_drive(sim, sim.config, 0.0);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("navd_determinism_" + std::to_string(getpid()) + ".csv");
  io::write_table_csv(file.string(), d.solution);
  const std::string bytes = read_file(file.string());
  std::filesystem::remove(file);
  EXPECT_GT(d.solution.rows(), 20000u);
  EXPECT_EQ(fnv1a(bytes), kVan120sSolutionFnv1a) << std::hex << "0x" << fnv1a(bytes);
}

}  // namespace
}  // namespace navd::test
