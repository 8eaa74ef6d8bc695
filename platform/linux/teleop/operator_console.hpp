#pragma once
// What the operator holds on the remote, frame by frame: speed and yaw-rate targets
// (clamped to the configured limits) and the request as a level. A terminal has no key-up,
// so a key press holds its request for kKeyHoldFrames frames (0.2 s at 50 Hz) and a
// repeated press (auto-repeat) holds it on; a joystick button holds it exactly while down.

#include <cstdint>

#include "firmware/protocol/drive_command.hpp"

namespace twip::platform {

inline constexpr uint32_t kKeyHoldFrames = 10;

class OperatorConsole {
 public:
  OperatorConsole(double max_speed_mps, double max_yaw_rate_radps);

  void set_targets(double speed_mps, double yaw_rate_radps);  // clamped
  void nudge(double dspeed_mps, double dyaw_rate_radps) { set_targets(speed_ + dspeed_mps, yaw_ + dyaw_rate_radps); }
  void stop() { set_targets(0.0, 0.0); }
  // A press: `request` for the next kKeyHoldFrames frames.
  void press(protocol::OperatorRequest request);
  // A button level (joystick): the request of the button held down now, kNone for none.
  void hold(protocol::OperatorRequest request) { held_ = request; }

  // The command of the next frame (counter left to the sender); advances the key hold.
  protocol::DriveCommand next_frame();

  double speed_mps() const { return speed_; }
  double yaw_rate_radps() const { return yaw_; }

 private:
  double max_speed_;
  double max_yaw_;
  double speed_ = 0.0;
  double yaw_ = 0.0;
  protocol::OperatorRequest pressed_ = protocol::OperatorRequest::kNone;
  uint32_t frames_left_ = 0;
  protocol::OperatorRequest held_ = protocol::OperatorRequest::kNone;  // a button that is down
};

}  // namespace twip::platform
