#pragma once
// One scenario run measured: run_scenario with the scenario's own controller (the firmware
// in the loop) and every row folded into a MetricsAccumulator, so the study (which also
// writes the run log) and the sweep (which does not) measure a run in exactly one way, and a
// sweep case re-run with `twip-sim run` reproduces the sweep's numbers.

#include "sim_host/report/metrics.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

// `log` may be null. Throws ScenarioError when the plant or the firmware rejects the scenario.
RunMetrics measured_run(const Scenario& scenario, double start_window_s, RunLog* log);

}  // namespace twip::sim
