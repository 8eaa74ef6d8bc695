#pragma once
// Planar torque (and an optional yaw difference) to the two wheel motors, within each
// motor's torque and slew limits.
//
// Usage:
//   twip::TorqueAllocator alloc{twip::TorqueAllocator::Params{}};
//   twip::TorqueAllocation a = alloc.update(controller_out.tau_nm);  // yaw_nm defaults to 0
//   // a.torque_nm -> ActuatorCommand; a.saturated() -> next tick's ControllerInput
//   alloc.reset();  // whenever torque is switched off, so the next ramp starts at 0
//
// left = tau/2 - yaw/2, right = tau/2 + yaw/2. Balance comes first: tau is clipped to the
// two-motor budget, then yaw gets only the headroom left in the more loaded motor. A
// non-finite demand gives zero torque at once (the supervisor faults on the flag).

#include <array>

#include "hal/types/sensor_frame.hpp"

namespace twip {

struct TorqueAllocation {
  std::array<float, kWheelCount> torque_nm{};  // per-motor command, forward positive
  float tau_nm = 0.0f;         // planar torque actually commanded: the sum of both
  bool clipped = false;        // the demand exceeded the per-motor torque limit
  bool tau_clipped = false;    // the planar torque exceeded the two-motor budget
  bool yaw_clipped = false;    // the yaw difference exceeded the headroom balance left
  bool slew_limited = false;   // the slew limit held a motor back this tick
  bool nonfinite_input = false;  // tau or yaw was NaN/inf: torque forced to zero

  bool saturated() const { return clipped || slew_limited || nonfinite_input; }
  // The planar torque is not what was asked (a clipped yaw difference leaves it intact).
  bool planar_saturated() const { return tau_clipped || slew_limited || nonfinite_input; }
};

class TorqueAllocator {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float max_torque_nm = 19.0f;  // N m, per motor (paper Sec V: RV reducer limit)
    // N m/s, per motor: 1 N m per 1 kHz tick, 0 -> 19 N m in 19 ms, much faster than the
    // 4-6 rad/s balance dynamics yet no torque step into the reducer.
    float slew_nmps = 1000.0f;

    const char* validate() const;
  };

  explicit TorqueAllocator(const Params& params) : p_(params) {}
  void reset() { last_nm_ = {}; }
  TorqueAllocation update(float tau_nm, float yaw_nm = 0.0f);

 private:
  Params p_;
  std::array<float, kWheelCount> last_nm_{};
};

}  // namespace twip
