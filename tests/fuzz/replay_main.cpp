// The gcc build's driver of a fuzz target (no libFuzzer): runs every file of
// the directories named on the command line through LLVMFuzzerTestOneInput
// once. A broken invariant or a sanitizer report aborts; a directory that
// holds no input fails, so a lost corpus cannot pass.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/fuzz_support.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  for (int a = 1; a < argc; ++a) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(argv[a], ec))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
    if (ec || files.empty()) {
      std::fprintf(stderr, "%s: no inputs (%s)\n", argv[a], ec ? ec.message().c_str() : "empty");
      return 1;
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("%s: %zu inputs\n", argv[a], files.size());
  }
  return 0;
}
