#include "io/nav_csv.h"

#include <numeric>

#include "io/csv_header.h"
#include "io/csv_writer.h"
#include "io/sample_rows.h"

namespace navd::io {

ReadResult<NavTable> read_table_csv(const std::string& path,
                                    const std::vector<std::string>& required) {
  TextFile file(path);
  const CsvHeader header = CsvHeader::read(file);
  const std::size_t t = header.require({"t_s"})[0];
  header.require(required);
  ReadResult<NavTable> out{NavTable(header.names()), {}};
  std::vector<std::size_t> source(header.size());
  std::iota(source.begin(), source.end(), std::size_t{0});
  detail::read_table_rows(file, split_csv, header.names(), t, source, out);
  return out;
}

ReadResult<NavTable> read_nav_csv(const std::string& path) {
  return read_table_csv(path, nav_columns());
}

ReadResult<NavTable> read_truth_sensors_csv(const std::string& path) {
  return read_table_csv(path, {"t_s"});
}

void write_table_csv(const std::string& path, const NavTable& table, const std::string& comment) {
  CsvWriter w(path, column_specs(table.columns()), comment);
  for (std::size_t r = 0; r < table.rows(); ++r) w.write_row(table.row(r));
  w.close();
}

}  // namespace navd::io
