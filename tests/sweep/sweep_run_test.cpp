#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/measured_run.hpp"
#include "sim_host/sweep/sweep_outputs.hpp"
#include "sim_host/sweep/sweep_run.hpp"
#include "sim_host/sweep/sweep_summary.hpp"
#include "sweep_files.hpp"

using namespace twip::sim;
using twip::test::kSmallSweep;
using twip::test::sweep_scratch;

namespace {

SweepResult run_small(int jobs, const std::string& dir) {
  SweepOptions opt;
  opt.jobs = jobs;
  opt.out_dir = (sweep_scratch() / dir).string();
  return run_sweep(parse_sweep_spec(kSmallSweep, "small.toml"), opt);
}

const SweepResult& two_threads() {
  static const SweepResult r = run_small(2, "j2");
  return r;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a sweep gives byte-identical runs.csv and sweep.json on 1 and 2 threads") {
  const SweepResult one = run_small(1, "j1");
  const SweepResult& two = two_threads();
  REQUIRE(one.runs.size() == 12);
  CHECK(sweep_runs_csv(one) == sweep_runs_csv(two));
  CHECK(sweep_json(one, summarise_sweep(one)) == sweep_json(two, summarise_sweep(two)));
  // AND the rows are in case order, controller order within a case
  CHECK(two.runs[0].sweep_case->index == 0);
  CHECK(two.runs[1].controller == twip::ControllerKind::kLqrEpe);
  CHECK(two.runs[11].sweep_case->index == 5);
}

TEST_CASE("a sweep case re-run as a single scenario gives the sweep's numbers") {
  const SweepResult& r = two_threads();
  for (std::size_t j : {std::size_t{0}, std::size_t{7}}) {
    const SweepRun& run = r.runs[j];
    // WHEN the case file the report points at is loaded and run with that controller
    Scenario s = load_scenario(r.case_path(run.sweep_case->index));
    s.controller = run.controller;
    const RunMetrics m = measured_run(s, kSweepStartWindowS, nullptr);
    // THEN every metric is the same double
    CHECK(m.rms_pos_err_m == run.metrics.rms_pos_err_m);
    CHECK(m.rms_vel_err_mps == run.metrics.rms_vel_err_mps);
    CHECK(m.max_abs_tilt_rad == run.metrics.max_abs_tilt_rad);
    CHECK(m.fell == run.metrics.fell);
    CHECK(m.ran_away == run.metrics.ran_away);
    CHECK(m.duration_s == run.metrics.duration_s);
  }
  // AND the printed command names that file and controller
  CHECK(rerun_command(r, r.runs[7]).find("case-0003.toml --controller lqr-epe") != std::string::npos);
}

TEST_CASE("the sweep's outputs: a CSV row per run, per-controller counts that add up, the report's commands") {
  const SweepResult& r = two_threads();
  const std::vector<ControllerSummary> summary = summarise_sweep(r);
  SweepReportContext ctx;
  ctx.command = "twip-sim sweep small.toml";
  write_sweep_outputs(r, summary, ctx);
  std::istringstream csv(slurp(r.out_dir + "/runs.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  CHECK(lines == 1 + 12);
  REQUIRE(summary.size() == 2);
  for (const ControllerSummary& s : summary) {
    CHECK(s.runs == 6);
    int failed = 0;
    for (const SweepRun& run : r.runs)
      if (run.controller == s.controller) failed += run.failed();
    CHECK(s.failed == failed);
    CHECK(s.worst.size() == 5);
    CHECK(s.rms_pos_m.p50 <= s.rms_pos_m.p95);
  }
  const std::string md = slurp(r.out_dir + "/report.md");
  CHECK(md.find("twip-sim run " + r.case_path(r.runs[summary[0].worst[0]].sweep_case->index)) != std::string::npos);
  CHECK(std::filesystem::exists(r.case_path(5)));
  CHECK(slurp(r.out_dir + "/sweep.json").find("\"controller\": \"lqr-epe\"") != std::string::npos);
}
