#include "tests/accuracy/long_drive.h"

namespace navd::test {

sim::Scenario long_van(double duration_s) {
  sim::Scenario sc = sim::load_scenario("van");
  const std::vector<sim::Segment> lap(sc.motion.segments.begin() + 1, sc.motion.segments.end());
  double t = sc.motion.segments.front().duration_s;
  for (const sim::Segment& s : lap) t += s.duration_s;
  while (t < duration_s) {
    for (const sim::Segment& s : lap) {
      sc.motion.segments.push_back(s);
      t += s.duration_s;
    }
  }
  sc.duration_s = duration_s;
  return sc;
}

}  // namespace navd::test
