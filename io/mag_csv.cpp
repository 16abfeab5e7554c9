#include "io/mag_csv.h"

#include <stdexcept>

#include "io/csv_header.h"
#include "io/sample_rows.h"

namespace navd::io {

std::vector<std::string> mag_columns() { return {"t_s", "mag_x_nT", "mag_y_nT", "mag_z_nT"}; }

ReadResult<std::vector<MagSample>> read_mag_csv(const std::string& path) {
  TextFile file(path);
  const CsvHeader header = CsvHeader::read(file);
  const auto c = header.require(mag_columns());
  header.reject_unknown(mag_columns());
  const detail::MagLayout layout{c[0], {c[1], c[2], c[3]}};
  return detail::read_rows<MagSample>(file, split_csv, header.names(), layout);
}

MagCsvWriter::MagCsvWriter(std::string path, const std::string& comment)
    : out_(std::move(path), column_specs(mag_columns()), comment) {}

void MagCsvWriter::write(const MagSample& s) {
  const double row[4] = {ns_to_s(s.t_ns), s.B_m_nT.x(), s.B_m_nT.y(), s.B_m_nT.z()};
  out_.write_row(row);
}

void write_mag_csv(const std::string& path, const std::vector<MagSample>& samples,
                   const std::string& comment) {
  if (samples.empty()) throw std::invalid_argument(path + ": no magnetometer samples to write");
  MagCsvWriter w(path, comment);
  for (const auto& s : samples) w.write(s);
  w.close();
}

}  // namespace navd::io
