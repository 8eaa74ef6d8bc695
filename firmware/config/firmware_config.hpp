#pragma once
// FirmwareConfig: every setting the owner of a robot chooses, in one value (issue 13). A robot
// file (robots/*.toml) is this value written down; the board gets it at build time from a
// generated header, host runners at start-up, and the parameter store keeps it across power
// cycles. Every component's Params is derived from it by one function (firmware_app_params);
// durations stay in seconds there, and each component turns them into ticks of its dt once,
// when it is built.
//
//   twip::config::FirmwareConfig c;                       // the paper's WIP-Bot
//   c.robot.m_b = 31.5f;                                  // a heavier body
//   c.gains = twip::config::derived_gains_keeping_lqr(c);  // surfaces for it (LQR: the host's CARE)
//   const char* bad = twip::config::validate(c);         // nullptr, or the first bad field
//   twip::app::FirmwareAppParams p = twip::config::firmware_app_params(c, dt_s);
//
// The settable fields, with unit, range and meaning, are the table in param_table.hpp.

#include <array>
#include <cstdint>

#include "firmware/control/lqr_gains.hpp"
#include "firmware/control/smc.hpp"
#include "firmware/control/smc_epe.hpp"
#include "firmware/control/torque_allocator.hpp"
#include "firmware/estimation/attitude_estimator.hpp"
#include "firmware/control/sliding_surface.hpp"
#include "firmware/loop/command.hpp"
#include "firmware/model/robot_params.hpp"
#include "firmware/protocol/motor_mapping.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/supervisor/supervisor.hpp"

namespace twip::app {
struct FirmwareAppParams;
}

namespace twip::config {

// The gains the controllers run with. A robot file may give them; when it does not, the host
// derives them for its robot (the LQR set by CARE, the sliding surfaces by surface_for_robot).
struct ControllerGains {
  std::array<float, 4> lqr = lqr_gains::kGain;  // N m/rad, N m s/rad, N m/rad, N m s/rad on
                                                // [theta_b, dtheta_b, theta_w, dtheta_w]; also lqr-epe's feedback
  SurfaceGains surface{};                       // c1 1/s, c2 -, c3 1/s: smc's and smc-epe's sliding surface
  float smc_rho = Smc::Params{}.rho;            // rad/s^2, plain SMC's switching gain, eq (20) (paper Sec IV: 10)
  float smc_epe_rho = SmcEpe::kRho;             // rad/s^2, smc-epe's switching gain (paper Sec IV: 5)
  float phi = Smc::Params{}.phi;                // rad/s, boundary layer of both sliding modes
};

// CanSimpleMotorsParams' default generation (firmware/app/cansimple_motors.hpp), without
// including the app layer here.
constexpr protocol::odrive::Generation app_motor_defaults_generation() { return protocol::odrive::Generation::k06; }

struct FirmwareConfig {
  RobotParams robot{};  // masses, inertias, geometry: the model every estimator and controller uses
  std::array<protocol::MotorParams, kWheelCount> motor{protocol::left_motor_defaults(),
                                                       protocol::right_motor_defaults()};
  // Each default is its component's own (one number in the tree), in the table's units.
  float torque_limit_nm = TorqueAllocator::Params{}.max_torque_nm;  // N m per wheel (paper Sec V: 19, the RV reducer's limit)
  float torque_slew_nmps = TorqueAllocator::Params{}.slew_nmps;     // N m/s per wheel: 0 -> 19 N m in 19 ms
  protocol::odrive::Generation odrive = app_motor_defaults_generation();  // the drivers' ODrive firmware (0.5 or 0.6)
  float heartbeat_timeout_s = 0.3f;  // s without a driver heartbeat before it counts as missing (3 ODrive beats)
  float telemetry_period_s = 0.01f;  // s between status/state telemetry frames (100 Hz)
  float imu_height_m = AttitudeEstimator::Params{}.imu_height_m;  // m, the IMU up the body axis from the axle
  float balance_entry_rad = Supervisor::Params{}.balance_entry_rad;  // rad, |theta_b| allowed at arming
  float arm_max_pitch_rate_radps = Supervisor::Params{}.arm_max_pitch_rate_radps;  // rad/s, |dtheta_b| allowed at arming
  float arm_max_speed_mps = Supervisor::Params{}.arm_max_speed_mps;  // m/s, |path speed| allowed at arming
  float tilt_limit_rad = Supervisor::Params{}.tilt_limit_rad;        // rad, |theta_b| beyond which BALANCE faults
  float disarm_hold_s = Supervisor::Params{}.disarm_hold_s;          // s at rest after a disarm before torque off
  ControllerKind controller = ControllerKind::kSmcEpe;  // the controller the robot runs
  ControllerGains gains = default_gains();

  // The gains the firmware's designs give the paper's robot (the compiled-in LQR set is its CARE design).
  static ControllerGains default_gains();
};

// The sliding surface designed for `c.robot` (surface_for_robot) and the given LQR set; the
// host replaces `lqr` by its CARE design (sim_host/tools/lqr_design) when the robot changed.
ControllerGains derived_gains_keeping_lqr(const FirmwareConfig& c);

// nullptr when `c` can run, else the first bad field's table name ("robot.m_b", "gains.c2"; "gains.lqr"
// for an LQR set that does not stabilise the robot).
// Every field within its table range, then the whole: the sliding surfaces and the LQR set
// against the robot (zero dynamics, c g-hat singularity, closed-loop stability), each sliding
// mode's switching torque rho / |c g-hat| within the planar budget 2 x torque_limit, the
// supervisor's limits together, both wheels counting alike on distinct node ids. A config it
// accepts derives Params that FirmwareApp accepts (tests/config).
const char* validate(const FirmwareConfig& c);

// N m of planar torque per rad/s^2 of switching gain at upright: 1 / |c g-hat| of the config's
// surface on its robot. validate() keeps rho times this within 2 x torque_limit.
float switching_torque_per_rho(const FirmwareConfig& c);

// Every component's Params from `c`, each on the tick `dt_s` (durations stay seconds) and the
// loop's one robot c.robot.
app::FirmwareAppParams firmware_app_params(const FirmwareConfig& c, float dt_s);

}  // namespace twip::config
