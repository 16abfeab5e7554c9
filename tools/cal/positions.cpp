#include "tools/cal/positions.h"

#include <algorithm>
#include <cmath>

namespace navd::cal {
namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

void average(const std::vector<Eigen::Vector3d>& samples, Position& p) {
  Eigen::Vector3d med, limit;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> x(samples.size()), dev(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) x[i] = samples[i](c);
    med(c) = median(x);
    for (std::size_t i = 0; i < samples.size(); ++i) dev[i] = std::abs(x[i] - med(c));
    limit(c) = kOutlierMads * 1.4826 * median(dev);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  int kept = 0;
  for (const Eigen::Vector3d& s : samples) {
    // Fewer than 3 samples or a constant channel: nothing to judge by.
    const bool out =
        samples.size() >= 3 && (((s - med).cwiseAbs() - limit).array() > 0.0 && limit.array() > 0.0).any();
    if (out) continue;
    sum += s - med;
    sq += (s - med).cwiseAbs2();
    ++kept;
  }
  p.samples = static_cast<int>(samples.size());
  p.rejected = p.samples - kept;
  p.v_V = med + sum / kept;
  if (kept > 1) p.v_sigma_V = ((sq - sum.cwiseAbs2() / kept) / (kept - 1) / kept).cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

std::string Position::label() const {
  std::string s;
  for (const auto& k : key) s += (s.empty() ? "" : " ") + k;
  return s + " (lines " + std::to_string(first_line) + "-" + std::to_string(last_line) + ")";
}

std::vector<Position> group_positions(const CalCsv& in, const std::vector<std::string>& key_columns,
                                      const std::array<std::string, 3>& volt_columns) {
  std::vector<std::size_t> kc;
  for (const auto& k : key_columns) kc.push_back(in.column(k));
  std::array<std::size_t, 3> vc{};
  for (int i = 0; i < 3; ++i) vc[i] = in.column(volt_columns[i]);
  // Numeric keys compare as numbers ("30" and "30.0" are the same attitude).
  auto same_key = [&](std::size_t a, std::size_t b) {
    for (const std::size_t c : kc) {
      if (in.names()[c] == "axis") {
        if (in.text(a, c) != in.text(b, c)) return false;
      } else if (in.number(a, c) != in.number(b, c)) {
        return false;
      }
    }
    return true;
  };
  std::vector<Position> out;
  std::vector<Eigen::Vector3d> samples;
  for (std::size_t r = 0; r < in.rows(); ++r) {
    if (r == 0 || !same_key(r, r - 1)) {
      if (!samples.empty()) average(samples, out.back());
      samples.clear();
      Position p;
      p.first_row = r;
      p.first_line = in.line(r);
      for (const std::size_t c : kc) p.key.push_back(in.names()[c] + "=" + in.text(r, c));
      out.push_back(p);
    }
    out.back().last_line = in.line(r);
    samples.emplace_back(in.number(r, vc[0]), in.number(r, vc[1]), in.number(r, vc[2]));
  }
  if (!samples.empty()) average(samples, out.back());
  return out;
}

}  // namespace navd::cal
