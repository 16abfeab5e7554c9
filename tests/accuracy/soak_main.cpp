// soak_drive HOURS [SEED]: the long-run figures of issue 14, section 3, over
// a simulated drive of HOURS in fast replay (scripts/soak): the
// covariance's symmetry, smallest eigenvalue and condition numbers, and the
// NEES per hour.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/accuracy/long_drive.h"
#include "tests/accuracy/soak.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: soak_drive HOURS [SEED]\n");
    return 2;
  }
  const double hours = std::stod(argv[1]);
  const std::uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 1;
  const navd::sim::Simulation sim = navd::sim::simulate(navd::test::long_van(hours * 3600.0), seed);
  const navd::test::SoakResult r = navd::test::soak(sim, sim.config, 120.0);
  std::printf("%s\n", navd::runtime::run_summary(r.run).c_str());
  std::printf("covariance: %zu checks (1 Hz), not SPD %zu, max asymmetry %.3g, min eigenvalue %.3g, "
              "max condition %.3g, of the correlation matrix %.3g\n",
              r.P.checks, r.P.not_spd, r.P.max_asymmetry, r.P.min_eigenvalue, r.P.max_condition,
              r.P.max_condition_correlation);
  std::printf("NEES band [%.3f, %.3f] (chi-square 3 dof, two-sided 95 %%)\n", r.band_lo, r.band_hi);
  std::printf("hour  mean NEES pos vel att   inside pos vel att   max horizontal sigma (m)\n");
  for (std::size_t h = 0; h < r.hours.size(); ++h) {
    const navd::test::SoakHour& x = r.hours[h];
    std::printf("%4zu  %6.2f %6.2f %6.2f   %6.3f %6.3f %6.3f   %.3f\n", h, x.mean_nees[0], x.mean_nees[1],
                x.mean_nees[2], x.inside[0], x.inside[1], x.inside[2], x.sigma_h_max_m);
  }
  const navd::test::SoakHour& a = r.all;
  std::printf(" all  %6.2f %6.2f %6.2f   %6.3f %6.3f %6.3f   %.3f\n", a.mean_nees[0], a.mean_nees[1], a.mean_nees[2],
              a.inside[0], a.inside[1], a.inside[2], a.sigma_h_max_m);
  return r.P.not_spd == 0 && r.run.counters.numerical_faults == 0 ? 0 : 1;
}
