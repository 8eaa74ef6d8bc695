#include "firmware/estimation/equilibrium_point_estimator.hpp"

#include <cmath>

namespace twip {

EquilibriumPointEstimator::EquilibriumPointEstimator(const RobotParams& robot)
    : ratio_((robot.m_w + robot.m_b) * robot.r / (robot.m_b * robot.l_c)) {}

EquilibriumPoint EquilibriumPointEstimator::update(float alpha_hat_rad) const {
  EquilibriumPoint out;
  if (!std::isfinite(alpha_hat_rad)) {
    out.valid = false;
    return out;
  }
  float arg = ratio_ * std::sin(alpha_hat_rad);  // eq (27)
  if (arg > 1.0f || arg < -1.0f) {
    out.clamped = true;
    arg = arg > 0.0f ? 1.0f : -1.0f;
  }
  out.theta_b_rad = std::asin(arg);
  return out;
}

}  // namespace twip
