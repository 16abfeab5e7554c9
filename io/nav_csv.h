// truth.csv, solution.csv and truth_sensors.csv (docs/formats.md): CSV files
// of named numeric columns with a strictly increasing t_s, read into and
// written from a NavTable.
#pragma once

#include <string>
#include <vector>

#include "io/nav_table.h"
#include "io/read_report.h"

namespace navd::io {

/// Reads a CSV file of numeric columns, keeping every column by name. The
/// `required` columns and t_s must be present (FormatError naming the
/// missing ones); t_s must strictly increase (rows that do not are skipped).
ReadResult<NavTable> read_table_csv(const std::string& path,
                                    const std::vector<std::string>& required);

/// truth.csv or solution.csv: read_table_csv() requiring nav_columns().
ReadResult<NavTable> read_nav_csv(const std::string& path);

/// truth_sensors.csv: read_table_csv() requiring only t_s.
ReadResult<NavTable> read_truth_sensors_csv(const std::string& path);

/// Writes the table with the column_spec() format of each column. Throws
/// std::runtime_error on an I/O error.
void write_table_csv(const std::string& path, const NavTable& table,
                     const std::string& comment = "");

}  // namespace navd::io
