#include "sim_host/sil/firmware_in_the_loop.hpp"

// The scenario -> firmware configuration half of FirmwareInTheLoop (firmware_in_the_loop.hpp):
// what twip-fw needs from a scenario, in its own object so that twip-fw links the scenario
// library (twip_scenario) and not the simulator.

#include <cmath>
#include <string>
#include <string_view>

#include "firmware/config/param_table.hpp"
#include "sim_host/scenario/scenario_error.hpp"

namespace twip::sim {

config::FirmwareConfig firmware_config(const Scenario& s) {
  config::FirmwareConfig c = s.robot_file.config;
  c.robot = s.firmware_robot.as<float>();
  c.torque_limit_nm = static_cast<float>(s.plant.motor.torque_limit_nm);  // the number the plant saturates at
  // The scenario's encoders count sensors.counts_per_rev per wheel turn (the loader allows an
  // override only for direct-drive motors).
  const float gear = c.motor[0].gear_ratio;
  for (protocol::MotorParams& m : c.motor)
    m.encoder_cpr = static_cast<int32_t>(std::lround(static_cast<double>(s.sensors.wheel.counts_per_rev) / gear));
  if (const char* bad = config::validate(c); bad != nullptr && std::string_view(bad).find("encoder_cpr") != std::string_view::npos)
    throw ScenarioError(s.path + ": key 'sensors.counts_per_rev': the motor drivers reject it (" + config_rejection(c) + ")");
  c = with_derived_gains(c, s.robot_file.lqr_given, s.robot_file.surface_given, s.path);
  if (const std::string why = config_rejection(c); !why.empty()) throw ScenarioError(s.path + ": [robot]: " + why);
  return c;
}

FirmwareInTheLoop::Params FirmwareInTheLoop::Params::for_scenario(const Scenario& s, ControllerKind kind) {
  Params p;
  p.config = firmware_config(s);
  const app::FirmwareAppParams derived = config::firmware_app_params(p.config, ControlLoop::kDefaultDt);
  p.loop = derived.loop;
  p.motors.left = p.config.motor[0];
  p.motors.right = p.config.motor[1];
  p.command.controller = kind;
  if (s.commands_given) {
    p.command.reference = ReferenceMode::kRemote;
  } else if (s.reference.position_m) {
    p.command.reference = ReferenceMode::kPosition;
    p.command.target_pos_m = static_cast<float>(*s.reference.position_m);
  } else {
    p.command.reference = ReferenceMode::kVelocity;
  }
  p.command.target_speed_mps = static_cast<float>(s.reference.speed_mps);
  p.command.target_yaw_rate_radps = static_cast<float>(s.reference.yaw_rate_at(0.0));
  if (const char* bad = p.validate()) throw ScenarioError(s.path + ": the firmware rejects its configuration (" + bad + ")");
  return p;
}

const char* FirmwareInTheLoop::Params::validate() const {
  if (motors.validate() != nullptr) return "motors";
  if (loop.validate() != nullptr) return "loop";
  if (loop.odometry.counts_per_rev != MotorDrivers(motors).wheel_counts_per_rev()) return "loop.odometry";
  return nullptr;
}

app::FirmwareAppParams FirmwareInTheLoop::Params::app(uint32_t rate_hz) const {
  app::FirmwareAppParams a = config::firmware_app_params(config, 1.0f / static_cast<float>(rate_hz));
  a.loop = loop;
  a.motors.motor = {motors.left, motors.right};
  a.drive = command;
  a.telemetry.trace = true;
  return a;
}

}  // namespace twip::sim
