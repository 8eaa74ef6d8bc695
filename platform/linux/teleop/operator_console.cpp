#include "platform/linux/teleop/operator_console.hpp"

#include <algorithm>

namespace twip::platform {

OperatorConsole::OperatorConsole(double max_speed_mps, double max_yaw_rate_radps)
    : max_speed_(max_speed_mps), max_yaw_(max_yaw_rate_radps) {}

void OperatorConsole::set_targets(double speed_mps, double yaw_rate_radps) {
  speed_ = std::clamp(speed_mps, -max_speed_, max_speed_);
  yaw_ = std::clamp(yaw_rate_radps, -max_yaw_, max_yaw_);
}

void OperatorConsole::press(protocol::OperatorRequest request) {
  pressed_ = request;
  frames_left_ = kKeyHoldFrames;
}

protocol::DriveCommand OperatorConsole::next_frame() {
  protocol::DriveCommand c;
  c.speed_mps = static_cast<float>(speed_);
  c.yaw_rate_radps = static_cast<float>(yaw_);
  // A button held down wins over a key press.
  c.request = held_ != protocol::OperatorRequest::kNone ? held_ : frames_left_ > 0 ? pressed_ : protocol::OperatorRequest::kNone;
  if (frames_left_ > 0) --frames_left_;
  return c;
}

}  // namespace twip::platform
