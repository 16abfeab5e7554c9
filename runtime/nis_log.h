// The NIS log ([output] nis_log, docs/formats.md): one row per fused or gated
// measurement, `t_s,type,dim,nis,accepted`, for checking the filter's
// consistency against the chi-square distribution of each type's dimension.
#pragma once

#include <fstream>
#include <string>

#include "filter/solution.h"

namespace navd::runtime {

class NisLogWriter {
 public:
  /// Creates the file and writes the header; throws std::runtime_error naming it.
  explicit NisLogWriter(const std::string& path);
  void write(const UpdateRecord& u);

 private:
  std::ofstream out_;
};

}  // namespace navd::runtime
