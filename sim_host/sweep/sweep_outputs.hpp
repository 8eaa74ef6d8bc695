#pragma once
// The files of a sweep in OUT/ (their layout is documented in README.md, "Robustness sweep"):
//   runs.csv    one row per run: case, ground, controller, every perturbation value, the
//               failure flags and the metrics of summary.json
//   sweep.json  per controller: counts and rates of falls, runaways, ground left, failures;
//               percentiles of the RMS errors; the envelope (sweep_summary.hpp)
//   report.md   the same for a reader, the worst cases with the command that re-runs each,
//               and the plots (sim_host/report/sweep_plots.py) when they were made
// Numbers are std::to_chars output: the same bytes for the same sweep on any thread count.

#include <string>
#include <vector>

#include "sim_host/sweep/sweep_run.hpp"
#include "sim_host/sweep/sweep_summary.hpp"

namespace twip::sim {

std::string sweep_runs_csv(const SweepResult& result);
std::string sweep_json(const SweepResult& result, const std::vector<ControllerSummary>& summary);

struct SweepReportContext {
  std::string command;     // the twip-sim command line that made the sweep
  double wall_s = 0.0;     // its wall time, s
  unsigned threads = 1;
  bool plots = false;      // OUT/*.png exist
};
std::string sweep_report_md(const SweepResult& result, const std::vector<ControllerSummary>& summary,
                            const SweepReportContext& ctx);

// The command that re-runs one sweep run as a single scenario.
std::string rerun_command(const SweepResult& result, const SweepRun& run);

// Writes runs.csv, sweep.json and report.md; throws std::runtime_error naming a path it
// cannot write.
void write_sweep_outputs(const SweepResult& result, const std::vector<ControllerSummary>& summary,
                         const SweepReportContext& ctx);

}  // namespace twip::sim
