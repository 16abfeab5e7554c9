#include "runtime/nis_log.h"

#include <stdexcept>

namespace navd::runtime {

NisLogWriter::NisLogWriter(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error(path + ": cannot create the NIS log ([output] nis_log)");
  out_ << "t_s,type,dim,nis,accepted\n";
}

void NisLogWriter::write(const UpdateRecord& u) {
  out_ << ns_to_s(u.t_ns) << ',' << meas_type_name(u.type) << ',' << u.dim << ',' << u.nis << ','
       << (u.accepted ? 1 : 0) << '\n';
}

}  // namespace navd::runtime
