#include "tools/obs/observability_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/time.h"
#include "filter/alignment.h"
#include "filter/earth.h"

namespace navd::obs {
namespace {

const char* const kNavNames[9] = {"dr_n_m",   "dr_e_m",   "dr_d_m",     "dv_n_mps",   "dv_e_mps",
                                  "dv_d_mps", "tilt_n_rad", "tilt_e_rad", "heading_rad"};

// The filter's covariance at one solution, per scaled state (NED for the
// navigation states).
struct VarianceAt {
  std::int64_t t_ns = 0;
  double speed_mps = 0.0;
  Eigen::VectorXd var;
};

const VarianceAt& nearest(const std::vector<VarianceAt>& v, std::int64_t t_ns) {
  auto it = std::lower_bound(v.begin(), v.end(), t_ns, [](const VarianceAt& a, std::int64_t t) { return a.t_ns < t; });
  if (it == v.end()) return v.back();
  if (it != v.begin() && t_ns - std::prev(it)->t_ns < it->t_ns - t_ns) return *std::prev(it);
  return *it;
}

WindowResult window(const ObsResult& r, const std::vector<VarianceAt>& var, const Eigen::VectorXd& prior_var,
                    std::size_t begin, std::size_t end, const std::string& label, const ObsOptions& opt) {
  WindowResult w;
  w.label = label;
  w.t0_s = ns_to_s(r.chunks[begin].t0_ns);
  w.t1_s = ns_to_s(r.chunks[end - 1].t1_ns);
  for (std::size_t c = begin; c < end; ++c) w.measurement_epochs += r.chunks[c].measurement_epochs;
  w.G = combine_chunks(r.chunks, begin, end);
  w.plain = analyse_gramian(w.G.plain, opt.rel_tol * w.G.plain.diagonal().sum());
  w.info = analyse_gramian(w.G.info, opt.info_tol);
  const VarianceAt& a = nearest(var, r.chunks[begin].t0_ns);
  const VarianceAt& b = nearest(var, r.chunks[end - 1].t1_ns);
  w.prior_ratio = b.var.cwiseQuotient(prior_var);
  w.window_ratio = b.var.cwiseQuotient(a.var);
  return w;
}

}  // namespace

ObsResult run_observability(const NavdConfig& cfg, const MagneticReference* mag_ref, const runtime::RunInputs& all,
                            const ObsOptions& opt) {
  runtime::RunInputs cut;
  if (opt.mag_alignment_only) {
    const double aligned_s = runtime::run_inputs(cfg, mag_ref, all, runtime::RunOptions{}, {}).aligned_at_s;
    cut = all;
    if (std::isfinite(aligned_s))
      cut.mag.erase(std::find_if(cut.mag.begin(), cut.mag.end(), [&](const MagSample& m) { return m.t_ns >= s_to_ns(aligned_s); }),
                    cut.mag.end());
  }
  const runtime::RunInputs& in = opt.mag_alignment_only ? cut : all;
  if (in.gps.empty()) throw std::invalid_argument("no GPS data: the filter cannot align");
  const StateLayout L(cfg.filter.states);
  const int n = L.n();
  ObsResult r;
  for (int i = 0; i < n; ++i) r.names.push_back(i < 9 ? kNavNames[i] : L.state_name(i));

  StateMatrix P0_n;
  prior_covariance(cfg.filter, L, Eigen::Matrix3d::Identity(), cfg.filter.align.roll_pitch_sigma_rad, P0_n);
  const Eigen::VectorXd prior_var = Eigen::VectorXd(P0_n.diagonal());
  r.prior_sigma = prior_var.cwiseSqrt();
  const Eigen::Matrix3d C_n_e = earth::C_n_e(in.gps.front().lat_rad, in.gps.front().lon_rad);
  StateMatrix S = StateMatrix::Identity(n, n);
  for (Block b : {Block::Pos, Block::Vel, Block::Att}) S.block<3, 3>(L.at(b), L.at(b)) = C_n_e;
  S = S * r.prior_sigma.asDiagonal();

  GramianAccumulator acc(S, opt.chunk_s);
  std::vector<VarianceAt> var;
  runtime::FeedSinks sinks;
  sinks.observer = &acc;
  sinks.solution = [&](const Solution& s) {
    VarianceAt v{s.t_ns, s.v_n_mps.head<2>().norm(), Eigen::VectorXd(n)};
    v.var.head(9) = s.P_nav_n.diagonal();
    v.var.tail(n - 9) = s.sigma.tail(n - 9).cwiseAbs2();
    var.push_back(std::move(v));
  };
  runtime::run_inputs(cfg, mag_ref, in, runtime::RunOptions{}, sinks);
  acc.finish();
  r.chunks = acc.chunks();
  if (r.chunks.empty() || var.empty()) throw std::invalid_argument("the filter never aligned");

  for (const GramianChunk& c : r.chunks)
    r.chunk_motion.push_back(classify_motion(in.imu, c.t0_ns, c.t1_ns, nearest(var, (c.t0_ns + c.t1_ns) / 2).speed_mps,
                                             opt.motion));
  if (std::isfinite(opt.from_s) || std::isfinite(opt.to_s)) {
    std::size_t begin = r.chunks.size(), end = 0;
    for (std::size_t c = 0; c < r.chunks.size(); ++c) {
      const double mid = 0.5 * ns_to_s(r.chunks[c].t0_ns + r.chunks[c].t1_ns);
      if (mid >= opt.from_s && mid <= opt.to_s) begin = std::min(begin, c), end = c + 1;
    }
    if (begin >= end) throw std::invalid_argument("no filter step between --from and --to");
    r.windows.push_back(window(r, var, prior_var, begin, end, "from-to", opt));
  } else {
    for (const MotionWindow& m : merge_motion(r.chunk_motion))
      r.windows.push_back(window(r, var, prior_var, m.begin, m.end, motion_name(m.motion), opt));
  }
  r.windows.push_back(window(r, var, prior_var, 0, r.chunks.size(), "run", opt));
  return r;
}

std::string direction_text(const Eigen::VectorXd& v, const std::vector<std::string>& names, double min_abs) {
  std::vector<int> idx;
  for (int i = 0; i < v.size(); ++i)
    if (std::abs(v(i)) >= min_abs) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::abs(v(a)) > std::abs(v(b)); });
  // The sign of a direction is arbitrary: make the largest component positive.
  const double sign = !idx.empty() && v(idx.front()) < 0.0 ? -1.0 : 1.0;
  std::string out;
  char buf[64];
  for (int i : idx) {
    const double c = sign * v(i);
    std::snprintf(buf, sizeof buf, "%s%.2f %s", out.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + "),
                  std::abs(c), names[i].c_str());
    out += buf;
  }
  return out.empty() ? "(spread over all states)" : out;
}

}  // namespace navd::obs
