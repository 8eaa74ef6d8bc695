#pragma once
// Does a balancing state feedback tau = K (x - x_ref), x = [th_b, dth_b, th_w, dth_w],
// stabilise the robot it will run on? The closed loop of eq (1)-(2) linearised at upright on
// flat ground (UprightLinearT, with the robot's damping c_w) and the Routh-Hurwitz test of
// its characteristic polynomial. The LQR gains and lqr-epe's feedback are checked with
// it, because the compiled-in set (lqr_gains.hpp) was designed for one robot.
//
// Usage:
//   const twip::StateFeedbackCheck k = twip::check_state_feedback(robot, gain);
//   if (!k.stable) ...  // k.poly: p^4 + a3 p^3 + a2 p^2 + a1 p + a0

#include <array>

#include "firmware/model/robot_params.hpp"

namespace twip {

struct StateFeedbackCheck {
  std::array<double, 4> poly;  // a0 (1/s^4), a1 (1/s^3), a2 (1/s^2), a3 (1/s) of the closed loop
  bool stable;                 // all four closed-loop poles in the open left half plane
};

StateFeedbackCheck check_state_feedback(const RobotParams& robot, const std::array<float, 4>& gain);

}  // namespace twip
