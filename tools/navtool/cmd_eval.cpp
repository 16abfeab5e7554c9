// navtool eval: accuracy of a solution.csv against the truth (tools/post/eval.h).
#include <iostream>
#include <memory>

#include "io/input_format.h"
#include "io/nav_csv.h"
#include "tools/navtool/commands.h"
#include "tools/post/eval.h"
#include "tools/post/plot.h"

namespace {

struct Opts {
  std::string truth, solution, plot, truth_format = "csv";
  double from_s = 0.0;
  bool json = false;
};

int do_eval(const Opts& o) {
  const auto truth = navd::io::read_truth(o.truth, navd::io::parse_input_format(o.truth_format));
  const auto sol = navd::io::read_nav_csv(o.solution);
  std::cerr << truth.report.summary() << "\n" << sol.report.summary() << "\n";
  const navd::post::EvalResult r = navd::post::evaluate(truth.data, sol.data, o.from_s);
  std::cout << (o.json ? navd::post::to_json(r) + "\n" : navd::post::format_table(r));
  if (!o.plot.empty()) navd::post::plot_errors(r, o.plot);
  return 0;
}

}  // namespace

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("eval", "Errors of a solution against the truth: RMS, max, NEES");
  auto opts = std::make_shared<Opts>();
  sub->add_option("--truth", opts->truth, "truth.csv (or a KF-GINS .nav file)")->required();
  sub->add_option("--solution", opts->solution, "solution.csv")->required();
  sub->add_option("--from", opts->from_s, "evaluate from this t_s on (s)")->default_val(0.0);
  sub->add_option("--plot", opts->plot, "write the errors with +-3 sigma bounds to this PNG");
  sub->add_flag("--json", opts->json, "print the result as one JSON object");
  sub->add_option("--truth-format", opts->truth_format, "csv or kf-gins")
      ->check(CLI::IsMember({"csv", "kf-gins"}))
      ->default_val("csv");
  navd::tool::set_action(sub, [opts] { return do_eval(*opts); });
});
