#pragma once
// EquilibriumPointEstimator: the pitch at which the robot stands still on a slope, eq (27):
//   theta_b* = asin((m_w + m_b) r sin(alpha_hat) / (m_b l_c))     (eq 10: n12 sin th* = n22 sin a)
//
//   EquilibriumPointEstimator epe(robot);                    // robot.validate() == nullptr
//   const EquilibriumPoint eq = epe.update(slope.alpha_rad);  // eq.theta_b_rad: the pitch
//   reference
//
// The ratio (m_w + m_b) r / (m_b l_c) is 0.454 for the paper's robot: 10 deg of slope needs
// 4.52 deg of lean, 35 deg needs 15.1 deg. The asin argument is clamped to [-1, 1]: beyond it
// even a horizontal body (90 deg lean) cannot put its weight far enough ahead of the axle to
// hold the whole robot's weight component along the slope, i.e. no static equilibrium exists.
// With the paper's robot that needs |sin a| > 2.2, so it only guards other parameter sets
// (a light body on heavy wheels) and non-finite input; the result is flagged.

#include "firmware/model/robot_params.hpp"

namespace twip {

struct EquilibriumPoint {
  float theta_b_rad = 0.0f;  // equilibrium pitch, same sign as the slope (lean into the hill)
  bool clamped = false;      // the asin argument was outside [-1, 1] (no static equilibrium)
  bool valid = true;         // false: the slope input was non-finite; theta_b_rad is then 0
};

class EquilibriumPointEstimator {
 public:
  // `robot`: the masses, wheel radius and l_c of eq (27).
  explicit EquilibriumPointEstimator(const RobotParams& robot);
  void reset() {}  // stateless: the equilibrium depends on the current slope only
  EquilibriumPoint update(float alpha_hat_rad) const;

 private:
  float ratio_;  // (m_w + m_b) r / (m_b l_c)
};

}  // namespace twip
