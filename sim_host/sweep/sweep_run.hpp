#pragma once
// A sweep run: every case made (and written to OUT/cases/case-NNNN.toml), then every case run
// with every controller, the firmware's ControlLoop in the loop (measured_run.hpp, the path
// `twip-sim run` takes), spread over `jobs` threads. Results are in case order, controller
// order within a case, and do not depend on the thread count.

#include <functional>
#include <string>
#include <vector>

#include "sim_host/report/metrics.hpp"
#include "sim_host/sweep/sweep_case.hpp"
#include "sim_host/sweep/sweep_spec.hpp"

namespace twip::sim {

inline constexpr double kSweepStartWindowS = 2.0;  // s, the study's start window

struct SweepRun {
  const SweepCase* sweep_case = nullptr;
  ControllerKind controller = ControllerKind::kLqr;
  RunMetrics metrics;
  bool failed() const { return metrics.failed(); }
};

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepCase> cases;
  std::vector<SweepRun> runs;  // cases.size() x spec.controllers.size(), case-major
  // OUT/cases/case-NNNN.toml as the report prints it (relative to where twip-sim ran)
  std::string case_path(int index) const;
  std::string out_dir;
  double cases_wall_s = 0.0;  // wall time making and writing the cases (report.md only)
  double runs_wall_s = 0.0;   // wall time of the runs
};

struct SweepOptions {
  std::string out_dir = "out/sweep";
  int jobs = 0;  // threads; 0 = one per core
  // Called after each case is made and each run ends (serialised): phase "cases" or "runs".
  std::function<void(const char* phase, int done, int total)> progress;
};

// Throws ScenarioError (a case no loader accepts) or std::runtime_error (output not writable).
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace twip::sim
