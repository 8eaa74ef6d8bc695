#pragma once
// A Linux joystick (/dev/input/js*, the kernel's joystick API, linux/joystick.h): every
// struct js_event read from the device updates the axes and buttons; the sticks give the
// speed and yaw-rate targets with a dead zone, the buttons the request levels.

#include <linux/joystick.h>

#include <array>
#include <cstdint>

namespace twip::platform {

struct JoystickMap {
  uint32_t axis_speed = 1;     // pushed forward reads negative: forward speed
  uint32_t axis_yaw = 0;       // pushed left reads negative: turn left (positive yaw rate)
  uint32_t button_arm = 0;
  uint32_t button_estop = 1;
  uint32_t button_disarm = 2;
  uint32_t button_reset = 3;
  double dead_zone = 0.1;      // fraction of full deflection read as zero
};

class JoystickState {
 public:
  static constexpr size_t kMaxAxes = 256;
  static constexpr size_t kMaxButtons = 256;

  void apply(const js_event& e);  // the kernel's initial-state events (JS_EVENT_INIT) too

  // -1..1 of full deflection after the dead zone, rescaled so it starts at 0 at its edge.
  double axis(uint32_t index, double dead_zone) const;
  bool button(uint32_t index) const { return index < kMaxButtons && buttons_[index]; }

 private:
  std::array<int16_t, kMaxAxes> axes_{};
  std::array<bool, kMaxButtons> buttons_{};
};

}  // namespace twip::platform
