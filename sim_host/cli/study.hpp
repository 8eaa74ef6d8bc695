#pragma once
// A study: several scenarios, each run with several controllers, in process (the firmware's
// ControlLoop in the loop, sim_host/sil). Writes OUT/<scenario>/<controller>.csv (run-log
// layout) and OUT/summary.json, and returns the metrics in scenario-major, controller order.
// Runs are independent, so they are spread over threads; each run's bytes depend only on
// its scenario and seed, never on the thread count or timing.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim_host/report/metrics.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

// What the command line may change in every scenario of a study.
struct ScenarioOverrides {
  std::optional<uint64_t> seed;                 // [run] seed
  std::optional<double> planar_torque_limit_nm; // total of both motors: each gets half
  std::optional<double> duration_s;             // [run] duration
  std::optional<DynamicsModel> plant_model;     // [plant] model
  bool oracle_slope = false;                    // --oracle-slope: [controller] oracle_slope = true
  std::optional<RobotFile> robot;               // --robot FILE: replaces the scenario's robot (plant and firmware)
};

void apply_overrides(Scenario& s, const ScenarioOverrides& o);

struct StudySpec {
  std::vector<Scenario> scenarios;           // loaded; controller is taken from `controllers`
  std::vector<ControllerChoice> controllers; // each scenario runs with each of these
  std::string out_dir = "out";
  double start_window_s = 2.0;               // MetricsAccumulator::Params::start_window_s
  int threads = 0;                           // 0: one per core (at most one per run)
};

// Called after each run finishes, with the runs done so far and the total (any thread;
// calls are serialised).
using StudyProgress = std::function<void(int done, int total, const RunMetrics& last)>;

// Throws ScenarioError (bad scenario) or std::runtime_error (output not writable).
std::vector<RunMetrics> run_study(const StudySpec& spec, const StudyProgress& progress = {});

// The default study of issue 4: paper-sine, paper-piecewise, slope-updown, turn-sine from
// `scenario_dir`, with study_controllers().
StudySpec default_study(const std::string& scenario_dir);
// Every kind of the controller table (firmware/control/controller_kinds.hpp), in its order.
std::vector<ControllerChoice> study_controllers();

}  // namespace twip::sim
