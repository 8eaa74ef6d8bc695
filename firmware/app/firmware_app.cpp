#include "firmware/app/firmware_app.hpp"

#include <cstring>

namespace twip::app {

const char* FirmwareAppParams::validate() const {
  if (loop.validate() != nullptr) return "loop";
  if (motors.validate() != nullptr) return "motors";
  if (max_frames_per_tick == 0) return "max_frames_per_tick";
  if (static_cast<uint8_t>(drive.controller) > static_cast<uint8_t>(ControllerKind::kSmcEpePlus) ||
      static_cast<uint8_t>(drive.reference) > static_cast<uint8_t>(ReferenceMode::kRemote)) {
    return "drive";
  }
  if (link().validate() != nullptr) return "link";
  if (imu_check.validate() != nullptr) return "imu_check";
  if (encoder_check().validate() != nullptr) return "encoder_check";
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

uint8_t FirmwareAppParams::config_error_code() const {
  const char* bad = validate();
  if (bad == nullptr) return 0;
  constexpr const char* kParts[] = {"loop", "motors", "max_frames_per_tick", "drive", "link", "imu_check", "encoder_check"};
  for (uint8_t i = 0; i < sizeof(kParts) / sizeof(kParts[0]); ++i) {
    if (std::strcmp(bad, kParts[i]) == 0) return static_cast<uint8_t>(i + 1u);
  }
  return 0xFF;
}

}  // namespace twip::app
