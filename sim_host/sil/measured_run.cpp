#include "sim_host/sil/measured_run.hpp"

#include "firmware/control/smc.hpp"
#include "firmware/loop/control_loop.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace twip::sim {

RunMetrics measured_run(const Scenario& s, double start_window_s, RunLog* log) {
  const ControllerChoice c = s.controller;
  MetricsAccumulator::Params mp;
  mp.start_window_s = start_window_s;
  mp.tick_s = s.plant.tick_s;
  mp.planar_budget_nm = 2.0 * s.plant.motor.torque_limit_nm;
  mp.segment_slopes_rad = MetricsAccumulator::segment_slopes(s.plant.terrain);
  MetricsAccumulator acc(mp);
  // The SMC law of the firmware's defaults, asked only whether it would guard its inversion.
  const bool smc = c == ControllerKind::kSmc || c == ControllerKind::kSmcEpe;
  const ControlLoop::Params loop = ControlLoop::Params::for_robot(RobotParams{});
  const Smc law(loop.robot, c == ControllerKind::kSmc ? loop.controllers.smc : loop.controllers.smc_epe.smc);
  long guarded = 0, window = 0;
  auto sink = [&](const RunLogRow& row) {
    acc.add(row);
    if (!smc || row.t_s + 0.5 * mp.tick_s < mp.start_window_s) return;
    ControllerInput in;
    in.theta_b_rad = static_cast<float>(row.theta_b_rad);
    const float alpha = c == ControllerKind::kSmc ? 0.0f : static_cast<float>(row.alpha_hat_rad);
    guarded += law.law(in, 0.0f, 0.0f, alpha).status == ControllerStatus::kModelGuarded;
    ++window;
  };
  const RunResult r = run_scenario(s, scenario_controller(s), log, sink);
  if (log) log->close();
  RunMetrics m = acc.finish(s.name, controller_name(c), r.fell);
  m.ran_away_cause = cause_name(r.failure.cause);
  if (smc && window > 0) m.model_guard_fraction = static_cast<double>(guarded) / static_cast<double>(window);
  return m;
}

}  // namespace twip::sim
