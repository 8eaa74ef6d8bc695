#include "firmware/app/firmware_app.hpp"

#include <cstring>

namespace twip::app {

const char* FirmwareAppParams::validate() const {
  if (build_config_error != nullptr) return "build_config";
  if (loop.validate() != nullptr) return "loop";
  if (motors.validate() != nullptr || motors.dt_s != loop.dt_s) return "motors";
  if (max_frames_per_tick == 0) return "max_frames_per_tick";
  if (!is_controller_kind(drive.controller) ||
      static_cast<uint8_t>(drive.reference) > static_cast<uint8_t>(ReferenceMode::kRemote)) {
    return "drive";
  }
  if (link().validate() != nullptr) return "link";
  if (imu_check.validate() != nullptr) return "imu_check";
  if (encoder_check().validate() != nullptr) return "encoder_check";
  if (telemetry.validate() != nullptr || telemetry.dt_s != loop.dt_s) return "telemetry";
  return nullptr;
}

FirmwareAppParams with_settings(const FirmwareAppParams& base, const config::FirmwareConfig& c) {
  FirmwareAppParams p = config::firmware_app_params(c, base.loop.dt_s);
  const ControllerKind kind = p.drive.controller;
  p.drive = base.drive;
  p.drive.controller = kind;
  p.motors.generation = base.motors.generation;
  p.telemetry.trace = base.telemetry.trace;
  p.max_frames_per_tick = base.max_frames_per_tick;
  p.imu_check = base.imu_check;
  p.max_encoder_step_error_rad = base.max_encoder_step_error_rad;
  return p;
}

config::FirmwareConfig settings_of(const FirmwareAppParams& app) {
  config::FirmwareConfig c;
  c.robot = app.loop.robot;
  c.motor = app.motors.motor;
  c.torque_limit_nm = app.loop.allocator.max_torque_nm;
  c.torque_slew_nmps = app.loop.allocator.slew_nmps;
  c.heartbeat_timeout_s = app.motors.heartbeat_timeout_s;
  c.telemetry_period_s = app.telemetry.period_s;
  c.imu_height_m = app.loop.attitude.imu_height_m;
  const Supervisor::Params& s = app.loop.supervisor;
  c.balance_entry_rad = s.balance_entry_rad;
  c.arm_max_pitch_rate_radps = s.arm_max_pitch_rate_radps;
  c.arm_max_speed_mps = s.arm_max_speed_mps;
  c.tilt_limit_rad = s.tilt_limit_rad;
  c.disarm_hold_s = s.disarm_hold_s;
  c.controller = app.drive.controller;
  const Controllers::Params& k = app.loop.controllers;
  c.gains.lqr = k.lqr.gain;
  c.gains.surface = {k.smc.c1, k.smc.c2, k.smc.c3};
  c.gains.smc_rho = k.smc.rho;
  c.gains.smc_epe_rho = k.smc_epe.smc.rho;
  c.gains.phi = k.smc.phi;
  return c;
}

uint8_t FirmwareAppParams::config_error_code() const {
  const char* bad = validate();
  if (bad == nullptr) return 0;
  constexpr const char* kParts[] = {"loop",      "motors",        "max_frames_per_tick", "drive",
                                    "link",      "imu_check",     "encoder_check",       "build_config",
                                    "telemetry"};
  for (uint8_t i = 0; i < sizeof(kParts) / sizeof(kParts[0]); ++i) {
    if (std::strcmp(bad, kParts[i]) == 0) return static_cast<uint8_t>(i + 1u);
  }
  return 0xFF;
}

}  // namespace twip::app
