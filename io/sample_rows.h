// Row decoding shared by the CSV readers and the KF-GINS text readers: where
// each quantity sits in a row (a layout), how a row becomes a sample, and the
// read loop. Internal to navio.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/samples.h"
#include "io/nav_table.h"
#include "io/read_report.h"
#include "io/row_parser.h"
#include "io/text_file.h"

namespace navd::io::detail {

using Index3 = std::array<std::size_t, 3>;

struct ImuLayout {
  std::size_t t;
  Index3 w, f;                  // rates or increments, x y z
  std::optional<Index3> temp;   // accelerometer temperatures
  bool increments;
};

struct GpsLayout {
  std::size_t t, lat_deg, lon_deg, h;
  std::optional<Index3> v;      // NED velocity; a row may leave it empty
  Index3 sigma_r;               // NED position one-sigma
  std::optional<std::size_t> sigma_v, fix, t_rx;
};

struct MagLayout {
  std::size_t t;
  Index3 B;
};

bool parse_row(RowParser& row, const ImuLayout& l, ImuSample& s);
bool parse_row(RowParser& row, const GpsLayout& l, GpsSample& s);
bool parse_row(RowParser& row, const MagLayout& l, MagSample& s);

using Splitter = void (*)(std::string_view, std::vector<std::string_view>&);

/// Reads every remaining data line of the file into samples with the layout;
/// bad rows are counted in the report. Throws FormatError if the file holds
/// no data rows at all.
template <class Sample, class Layout>
ReadResult<std::vector<Sample>> read_rows(TextFile& file, Splitter split,
                                          std::vector<std::string> names, const Layout& layout) {
  ReadResult<std::vector<Sample>> out;
  out.data.reserve(file.rows_left(names.size()));
  RowParser row(out.report, file, std::move(names));
  std::vector<std::string_view> fields;
  std::string_view line;
  while (file.next(line)) {
    split(line, fields);
    Sample s;
    if (!row.begin(fields) || !parse_row(row, layout, s)) continue;
    row.accept();
    out.data.push_back(s);
  }
  if (out.report.rows_read == 0 && out.report.clean()) {
    throw FormatError(file.path(), 0, "", "no data rows");
  }
  return out;
}

/// Reads every remaining data line into out.data (a table with its columns
/// set): table column k comes from field source[k], all numbers, and field
/// time_field must strictly increase. Throws FormatError if the file holds no
/// data rows at all.
void read_table_rows(TextFile& file, Splitter split, std::vector<std::string> names,
                     std::size_t time_field, const std::vector<std::size_t>& source,
                     ReadResult<NavTable>& out);

}  // namespace navd::io::detail
