#include "sim_host/sil/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "sim_host/mujoco/sim_plant.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"

namespace twip::sim {

TickController zero_torque_controller(const Scenario& scenario) {
  const ReferenceSpec ref = scenario.reference;
  return [ref](const SensorFrame&, double t_s, const PlantState&, const PlantKinematics&) {
    TickDecision d;
    d.pos_ref_m = ref.speed_mps * t_s;
    d.vel_ref_mps = ref.speed_mps;
    d.yaw_rate_ref_radps = ref.yaw_rate_at(t_s);
    if (ref.position_m) {
      // A move to the target at the speed limit, then a hold (path position starts at 0).
      const double dist = std::fabs(*ref.position_m);
      const double done = std::min(dist, ref.speed_mps * t_s);
      d.pos_ref_m = std::copysign(done, *ref.position_m);
      d.vel_ref_mps = done < dist ? std::copysign(ref.speed_mps, *ref.position_m) : 0.0;
    }
    return d;
  };
}

TickDecision firmware_decision(const FirmwareReport& report, bool released, double r,
                               const PlantState& plant, double& offset_m) {
  TickDecision d;
  d.hold = !released;
  if (d.hold) offset_m = r * plant.theta_w - static_cast<double>(report.pos_m);
  d.tau_demand_nm = report.tau_cmd_nm;
  d.pos_ref_m = static_cast<double>(report.pos_ref_m) + offset_m;
  d.vel_ref_mps = report.vel_ref_mps;
  d.theta_b_ref_rad = report.theta_b_ref_rad;
  d.alpha_hat_rad = report.alpha_hat_rad;
  d.yaw_rate_ref_radps = report.yaw_rate_ref_radps;
  d.mode = mode_name(report.mode);
  d.tracking_hold = report.tracking_hold;
  return d;
}

TickController scenario_controller(const Scenario& scenario) {
  // Overrides since loading (--torque-limit) are checked before the firmware is configured for them.
  if (const EnvelopeViolation v = envelope_violation(scenario); !v.ok())
    throw ScenarioError(scenario.path + ": " + v.text());
  if (!scenario.controller) return zero_torque_controller(scenario);
  auto fw = std::make_shared<FirmwareInTheLoop>(scenario,
                                                FirmwareInTheLoop::Params::for_scenario(scenario, *scenario.controller));
  return [fw](const SensorFrame& frame, double t_s, const PlantState& plant, const PlantKinematics& kin) {
    return fw->step(frame, t_s, plant, kin);
  };
}

namespace {

std::unique_ptr<SimPlant> make_plant(const Scenario& s) {
  try {
    return make_sim_plant(s.plant, s.initial.x_m, s.initial_state());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.path + ": " + e.what());
  }
}

}  // namespace

RunResult run_scenario(const Scenario& s, const TickController& controller, RunLog* log, const RowSink& sink) {
  // The loader checked the file; overrides and the controller chosen since are checked here.
  if (const EnvelopeViolation v = envelope_violation(s); !v.ok()) throw ScenarioError(s.path + ": " + v.text());
  const std::unique_ptr<SimPlant> plant_ptr = make_plant(s);
  SimPlant& plant = *plant_ptr;
  SensorSuite sensors(s.sensors, s.run.seed);
  const double r = s.plant.robot.r;
  const int ticks = static_cast<int>(std::llround(s.run.duration_s / s.plant.tick_s));

  RunFailureMonitor::Params fp;
  fp.tick_s = s.plant.tick_s;
  RunFailureMonitor monitor(fp, s.plant.terrain);

  RunResult result;
  result.start_energy_j = plant.energy_j();
  const int max_hold_ticks = static_cast<int>(std::ceil(kMaxHold_s / s.plant.tick_s));
  while (result.ticks < ticks) {
    const PlantState x = plant.state();
    const PlantKinematics kin = plant.kinematics();
    if (std::fabs(x.theta_b) >= kFallTiltRad) {
      result.fell = true;
      break;
    }
    const double t = plant.time_s();
    const TickDecision d = controller(sensors.update(x, kin, plant.body_motion()), t, x, kin);
    if (d.hold) {
      if (++result.held_ticks > max_hold_ticks)
        throw ScenarioError(s.path + ": the controller never released the robot (still held after " +
                            std::to_string(max_hold_ticks) + " ticks, " + std::to_string(static_cast<int>(kMaxHold_s)) +
                            " s: the firmware never got ready to arm)");
      continue;
    }
    // The path truth: r theta_w (the planar plant's wheels roll without slip), or a 3D plant's
    // travel, which leaves out what a spinning wheel turned.
    const std::optional<Pose3d> pose = plant.pose3d();
    const double pos_m = pose ? pose->travel_m : r * x.theta_w;
    const double vel_mps = pose ? pose->travel_speed_mps : r * x.dtheta_w;
    plant.step(d.tau_nm);
    ++result.ticks;
    const RunFailure& failure = monitor.update(t, kin.x_m, pos_m, d.pos_ref_m, vel_mps, d.vel_ref_mps, d.tracking_hold);
    if (const std::optional<Pose3d> after = plant.pose3d(); after && after->off_ground_side) monitor.off_ground_side();
    if (log || sink) {
      RunLogRow row;
      row.t_s = t;
      row.x_m = kin.x_m;
      row.z_m = kin.z_m;
      row.alpha_rad = kin.alpha_rad;
      row.theta_b_rad = x.theta_b;
      row.dtheta_b_radps = x.dtheta_b;
      row.theta_w_rad = x.theta_w;
      row.dtheta_w_radps = x.dtheta_w;
      row.tau_cmd_nm = d.mode == kOpenLoopMode ? d.tau_nm[0] + d.tau_nm[1] : d.tau_demand_nm;
      row.tau_applied_nm = plant.applied_torque_nm()[0] + plant.applied_torque_nm()[1];
      row.pos_m = pos_m;
      row.pos_ref_m = d.pos_ref_m;
      row.vel_mps = vel_mps;
      row.vel_ref_mps = d.vel_ref_mps;
      row.theta_b_ref_rad = d.theta_b_ref_rad;
      row.alpha_hat_rad = d.alpha_hat_rad;
      row.mode = d.mode;
      row.psi_rad = x.psi;
      row.dpsi_radps = x.dpsi;
      row.dpsi_ref_radps = d.yaw_rate_ref_radps;
      row.plane_x_m = kin.plane_x_m;
      row.plane_y_m = kin.plane_y_m;
      row.tau_left_nm = plant.applied_torque_nm()[0];
      row.tau_right_nm = plant.applied_torque_nm()[1];
      row.failure = failure_name(failure);
      if (log) log->append(row);
      if (sink) sink(row);
    }
    if (failure.left_ground) break;
  }
  result.failure = monitor.failure();
  if (!result.fell && std::fabs(plant.state().theta_b) >= kFallTiltRad) result.fell = true;
  result.end_time_s = plant.time_s();
  result.end_x_m = plant.kinematics().x_m;
  result.end_energy_j = plant.energy_j();
  result.events = plant.events();
  return result;
}

}  // namespace twip::sim
