#include "tools/mon/nav_table_log.h"

#include <array>
#include <vector>

#include "io/nav_csv.h"

namespace navd::mon {
namespace {

std::vector<std::string> columns() {
  std::vector<std::string> c = io::nav_columns();
  const std::vector<std::string>& s = io::nav_sigma_columns();
  c.insert(c.end(), s.begin(), s.end());
  return c;
}

// The NAV members of the columns above, in their order (t_s aside).
constexpr std::array<const char*, 18> kMembers = {
    "lat",          "lon",          "altHAE",       "velN",          "velE",           "velD",
    "roll",         "pitch",        "heading",      "sigma_n_m",     "sigma_e_m",      "sigma_d_m",
    "sigma_vn_mps", "sigma_ve_mps", "sigma_vd_mps", "sigma_roll_deg", "sigma_pitch_deg", "sigma_heading_deg"};

}  // namespace

NavTableLog::NavTableLog(double clock_offset_s) : offset_s_(clock_offset_s), table_(columns()) {}

bool NavTableLog::take(const nlohmann::json& d) {
  if (!d.is_object() || d.value("class", "") != "NAV") return false;
  const auto t = d.find("t_mono_s");
  if (t == d.end() || !t->is_number()) return false;
  std::array<double, 1 + kMembers.size()> row{};
  row[0] = t->get<double>() - offset_s_;
  for (std::size_t i = 0; i < kMembers.size(); ++i) {
    const auto v = d.find(kMembers[i]);
    if (v == d.end() || !v->is_number()) return false;  // aligning: no solution
    row[i + 1] = v->get<double>();
  }
  if (table_.rows() > 0 && row[0] <= table_.t_s(table_.rows() - 1)) return false;
  table_.add_row(row.data());
  return true;
}

void NavTableLog::write(const std::string& path, const std::string& comment) const {
  io::write_table_csv(path, table_, comment);
}

}  // namespace navd::mon
