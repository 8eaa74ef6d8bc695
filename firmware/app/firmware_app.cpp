#include "firmware/app/firmware_app.hpp"

#include <cstring>

namespace twip::app {

const char* FirmwareAppParams::validate() const {
  if (build_config_error != nullptr) return "build_config";
  if (loop.validate() != nullptr) return "loop";
  if (motors.validate() != nullptr) return "motors";
  if (max_frames_per_tick == 0) return "max_frames_per_tick";
  if (!is_controller_kind(drive.controller) ||
      static_cast<uint8_t>(drive.reference) > static_cast<uint8_t>(ReferenceMode::kRemote)) {
    return "drive";
  }
  if (link().validate() != nullptr) return "link";
  if (imu_check.validate() != nullptr) return "imu_check";
  if (encoder_check().validate() != nullptr) return "encoder_check";
  return nullptr;
}

uint8_t FirmwareAppParams::config_error_code() const {
  const char* bad = validate();
  if (bad == nullptr) return 0;
  constexpr const char* kParts[] = {"loop",      "motors",        "max_frames_per_tick", "drive",
                                    "link",      "imu_check",     "encoder_check",       "build_config"};
  for (uint8_t i = 0; i < sizeof(kParts) / sizeof(kParts[0]); ++i) {
    if (std::strcmp(bad, kParts[i]) == 0) return static_cast<uint8_t>(i + 1u);
  }
  return 0xFF;
}

}  // namespace twip::app
