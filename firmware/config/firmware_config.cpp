#include "firmware/config/firmware_config.hpp"

#include <cmath>
#include <string_view>

#include "firmware/app/firmware_app.hpp"
#include "firmware/estimation/wheel_odometry.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/control/smc_epe.hpp"
#include "firmware/control/lqr_epe.hpp"

namespace twip::config {

// The defaults that two layers each hold (the estimator cannot include the protocol) agree.
static_assert(WheelOdometry::Params{}.counts_per_rev ==
                  protocol::left_motor_defaults().encoder_cpr * 1 /* gear_ratio 1 */,
              "the odometry's default resolution is the default motor's encoder");
static_assert(protocol::left_motor_defaults().gear_ratio == 1.0f && protocol::right_motor_defaults().gear_ratio == 1.0f,
              "the default motors are direct drive");

static_assert(app::CanSimpleMotorsParams{}.generation == app_motor_defaults_generation(),
              "FirmwareConfig's default ODrive generation is the drivers' default");

namespace {

// A sliding mode's bad field (Smc::Params::validate) as its table name.
const char* surface_field(const char* bad, const char* rho_field) {
  const std::string_view f(bad);
  if (f == "c1") return "gains.c1";
  if (f == "c2") return "gains.c2";
  if (f == "c3") return "gains.c3";
  if (f == "rho") return rho_field;
  if (f == "phi") return "gains.phi";
  return "robot";  // the model it was built from
}

// A supervisor's bad field as its table name (its durations and counts are not settable).
const char* supervisor_field(const char* bad) {
  const std::string_view f(bad);
  if (f == "tilt_limit_rad") return "supervisor.tilt_limit";
  if (f == "arm_max_pitch_rate_radps") return "supervisor.arm_max_pitch_rate";
  if (f == "arm_max_speed_mps") return "supervisor.arm_max_speed";
  if (f == "disarm_hold_s") return "supervisor.disarm_hold";
  return "supervisor.balance_entry";
}

// The controllers' Params straight from the config's gains (no surface design: the config
// holds the surface it runs).
Controllers::Params controller_params(const FirmwareConfig& c) {
  Controllers::Params k;
  k.smc.c1 = c.gains.surface.c1;
  k.smc.c2 = c.gains.surface.c2;
  k.smc.c3 = c.gains.surface.c3;
  k.smc.rho = c.gains.smc_rho;
  k.smc.phi = c.gains.phi;
  k.smc_epe.smc = k.smc;
  k.smc_epe.smc.rho = c.gains.smc_epe_rho;
  k.set_balance_gain(c.gains.lqr);
  return k;
}

Supervisor::Params supervisor_params(const FirmwareConfig& c, float dt_s) {
  Supervisor::Params s;
  s.dt_s = dt_s;
  s.balance_entry_rad = c.balance_entry_rad;
  s.arm_max_pitch_rate_radps = c.arm_max_pitch_rate_radps;
  s.arm_max_speed_mps = c.arm_max_speed_mps;
  s.tilt_limit_rad = c.tilt_limit_rad;
  s.disarm_hold_s = c.disarm_hold_s;
  return s;
}

}  // namespace

ControllerGains FirmwareConfig::default_gains() {
  ControllerGains g;
  g.surface = surface_for_robot(RobotParams{});
  return g;
}

ControllerGains derived_gains_keeping_lqr(const FirmwareConfig& c) {
  ControllerGains g = c.gains;
  g.surface = surface_for_robot(c.robot);
  return g;
}

app::FirmwareAppParams firmware_app_params(const FirmwareConfig& c, float dt_s) {
  // The loop's Params built in place (no 800-byte temporary on the board's stack).
  app::FirmwareAppParams p{ControlLoop::Params::for_robot(c.robot, dt_s)};
  p.loop.attitude.imu_height_m = c.imu_height_m;
  p.loop.controllers = controller_params(c);
  p.loop.controllers.lqr_epe.set_dt_s(dt_s);
  p.loop.allocator.max_torque_nm = c.torque_limit_nm;
  p.loop.allocator.slew_nmps = c.torque_slew_nmps;
  p.loop.supervisor = supervisor_params(c, dt_s);
  p.motors.motor = c.motor;
  // Both wheels must count alike (validate()); the loop's odometry takes the left one's.
  p.loop.odometry.counts_per_rev = static_cast<int32_t>(std::lround(protocol::wheel_counts_per_rev(c.motor[0])));
  p.motors.generation = c.odrive;
  p.motors.dt_s = dt_s;
  p.motors.heartbeat_timeout_s = c.heartbeat_timeout_s;
  p.telemetry.dt_s = dt_s;
  p.telemetry.period_s = c.telemetry_period_s;
  p.drive.controller = c.controller;
  p.drive.reference = ReferenceMode::kRemote;
  return p;
}

const char* validate(const FirmwareConfig& c) {
  for (const ParamField& f : param_fields())
    if (check_field(f, f.get(c)) != SetResult::kOk) return f.name;
  const float left_cpr = protocol::wheel_counts_per_rev(c.motor[0]);
  const float right_cpr = protocol::wheel_counts_per_rev(c.motor[1]);
  if (left_cpr != std::nearbyint(left_cpr) || !(left_cpr >= 64.0f) || !(left_cpr <= 16777216.0f))
    return "motor.left.gear_ratio";  // gear_ratio x encoder_cpr: whole wheel counts, within the odometry's range
  if (right_cpr != left_cpr) return "motor.right.gear_ratio";  // both wheels count alike
  if (c.motor[0].node_id == c.motor[1].node_id) return "motor.right.node_id";
  if (c.robot.validate() != nullptr) return "robot";
  // The whole: the gains against the robot (the parts FirmwareApp's own validation would name
  // only as "loop"); every other derived component takes table fields already in range.
  const Controllers::Params k = controller_params(c);
  if (const char* bad = k.smc.validate(c.robot)) return surface_field(bad, "gains.smc_rho");
  if (const char* bad = k.smc_epe.validate(c.robot)) return surface_field(bad, "gains.smc_epe_rho");
  // The switching term alone, rho / |c g-hat| at upright, must fit the planar torque budget
  // (both motors): beyond it the law saturates with the robot upright and still.
  const float switching_per_rho = switching_torque_per_rho(c);
  if (!(c.gains.smc_rho * switching_per_rho <= 2.0f * c.torque_limit_nm)) return "gains.smc_rho";
  if (!(c.gains.smc_epe_rho * switching_per_rho <= 2.0f * c.torque_limit_nm)) return "gains.smc_epe_rho";
  // A gain set whose closed loop on this robot is unstable (state_feedback_check.hpp).
  if (k.lqr.validate(c.robot) != nullptr || k.lqr_epe.validate(c.robot) != nullptr) return "gains.lqr";
  if (const char* bad = supervisor_params(c, ControlLoop::kDefaultDt).validate()) return supervisor_field(bad);
  return nullptr;
}

float switching_torque_per_rho(const FirmwareConfig& c) {
  const float cg = check_surface(c.robot, c.gains.surface).cg_upright;
  return 1.0f / std::fabs(cg);
}

}  // namespace twip::config
