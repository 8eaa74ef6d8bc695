#include "platform/linux/teleop/joystick_state.hpp"

#include <cmath>

namespace twip::platform {

void JoystickState::apply(const js_event& e) {
  const uint8_t type = e.type & static_cast<uint8_t>(~JS_EVENT_INIT);
  if (type == JS_EVENT_AXIS && e.number < kMaxAxes) axes_[e.number] = e.value;
  if (type == JS_EVENT_BUTTON && e.number < kMaxButtons) buttons_[e.number] = e.value != 0;
}

double JoystickState::axis(uint32_t index, double dead_zone) const {
  if (index >= kMaxAxes) return 0.0;
  const double v = std::fmax(-1.0, axes_[index] / 32767.0);
  const double m = std::fabs(v);
  if (m <= dead_zone) return 0.0;
  return std::copysign((m - dead_zone) / (1.0 - dead_zone), v);
}

}  // namespace twip::platform
