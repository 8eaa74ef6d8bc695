#pragma once
// The teleop's one live status line, from the firmware's telemetry on the bus: mode, speed
// (from the trace's velocity when the bus carries it), ready to arm, the runaway monitor's
// tracking hold, yaw rate and heading (status frame),
// tilt, slope estimate and the last fault seen, next to what the remote is sending. A field
// never received shows "--".

#include <cstdint>
#include <optional>
#include <string>

#include "firmware/protocol/drive_command.hpp"
#include "hal/can_frame.hpp"
#include "hal/types/control_output.hpp"

namespace twip::platform {

class StatusLine {
 public:
  // A frame from the bus; true when it was telemetry this line shows.
  bool accept(const hal::CanFrame& frame);

  std::string format(const protocol::DriveCommand& sending) const;

  std::optional<Mode> mode() const { return mode_; }
  // The status frame's ready light: STANDBY, upright, still, IMU calibrated; a press arms.
  bool arm_ready() const { return arm_ready_.value_or(false); }
  // The status frame's hold light: balancing, stopped because the robot could not follow; disarm.
  bool tracking_hold() const { return tracking_hold_.value_or(false); }
  FaultCode last_fault() const { return last_fault_; }

 private:
  std::optional<Mode> mode_;
  std::optional<float> speed_mps_;
  std::optional<float> yaw_rate_radps_;
  std::optional<float> heading_rad_;
  std::optional<bool> arm_ready_;
  std::optional<bool> tracking_hold_;
  std::optional<float> tilt_rad_;
  std::optional<float> slope_rad_;
  FaultCode last_fault_ = FaultCode::kNone;
};

}  // namespace twip::platform
