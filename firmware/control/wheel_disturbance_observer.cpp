#include "firmware/control/wheel_disturbance_observer.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* WheelDisturbanceObserver::Params::validate(const RobotParams& robot) const {
  if (robot.validate() != nullptr) return "robot";
  if (!positive_finite(dt_s)) return "dt_s";
  // Forward Euler of a first-order lag is stable and monotone for K dt < 1.
  if (!(gain_per_s > 0.0f) || !(gain_per_s * dt_s < 0.5f)) return "gain_per_s";
  if (!(alpha_max_rad > 0.0f && alpha_max_rad < 1.5f)) return "alpha_max_rad";
  return nullptr;
}

WheelDisturbanceObserver::WheelDisturbanceObserver(const RobotParams& robot, const Params& params)
    : p_(params), c_w_(robot.c_w), m_(InertiaTerms::from(robot)), s_max_(std::sin(params.alpha_max_rad)) {}

float WheelDisturbanceObserver::momentum(const Input& in) const {
  return m_.m22 * in.dtheta_w_radps + m_.m12 * std::cos(in.theta_b_rad + est_.alpha_rad) * in.dtheta_b_radps;
}

void WheelDisturbanceObserver::reset(const Input& in) {
  est_ = WheelDisturbance{};
  const float p = momentum(in);
  p_hat_ = std::isfinite(p) ? p : 0.0f;
}

WheelDisturbance WheelDisturbanceObserver::update(const Input& in) {
  const float p = momentum(in);
  const float phi_dot = in.dtheta_w_radps - in.dtheta_b_radps;
  const float next = p_hat_ + p_.dt_s * (in.tau_applied_nm - c_w_ * phi_dot - est_.torque_nm);
  if (!std::isfinite(p) || !std::isfinite(next) || !std::isfinite(in.tau_applied_nm)) return est_;
  if (in.wheels_slipping) {
    p_hat_ = p + est_.torque_nm / p_.gain_per_s;
    return est_;
  }
  p_hat_ = next;
  est_.torque_nm = p_.gain_per_s * (p_hat_ - p);
  float s = est_.torque_nm / m_.n22;
  s = s > s_max_ ? s_max_ : (s < -s_max_ ? -s_max_ : s);
  est_.alpha_rad = std::asin(s);
  return est_;
}

}  // namespace twip
