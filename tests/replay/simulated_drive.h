// A short van drive simulated by `navtool sim` into a private directory, and
// what its recording holds, for the replay tests to compare against.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "drivers/navlog/navlog_reader.h"
#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace navd::test {

struct RecordedStream {
  std::vector<std::vector<std::uint8_t>> payloads;
  std::vector<std::uint8_t> bytes;  // the payloads concatenated
};

class SimulatedDrive {
 public:
  /// The van scenario, with `raw_toml` (a [raw] table: docs/simulator.md)
  /// appended when given.
  explicit SimulatedDrive(double duration_s, const std::string& raw_toml = "") {
    std::string scenario = "van";
    if (!raw_toml.empty()) {
      scenario = dir_.file("scenario.toml");
      std::ifstream van(std::string(NAVD_SOURCE_DIR) + "/tools/sim/scenarios/van.toml");
      std::ofstream(scenario) << van.rdbuf() << "\n" << raw_toml;
    }
    const CommandResult r = navtool("sim --scenario " + scenario + " --seed 1 --duration " +
                                    std::to_string(duration_s) + " --out " + dir_.file("drive"));
    if (r.status != 0) ADD_FAILURE() << r.output;
    auto reader = drv::navlog::NavlogReader::open(navlog());
    drv::RawRecord rec;
    while (reader.next(rec)) {
      RecordedStream& s = streams_[rec.stream];
      s.payloads.emplace_back(rec.data, rec.data + rec.size);
      s.bytes.insert(s.bytes.end(), rec.data, rec.data + rec.size);
      ++records_;
    }
  }
  std::string navlog() const { return dir_.file("drive/raw.navlog"); }
  std::string file(const std::string& name) const { return dir_.file(name); }
  const RecordedStream& stream(std::uint16_t id) { return streams_[id]; }
  std::uint64_t records() const { return records_; }

 private:
  TempDir dir_;
  std::map<std::uint16_t, RecordedStream> streams_;
  std::uint64_t records_ = 0;
};

}  // namespace navd::test
