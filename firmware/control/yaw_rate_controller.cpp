#include "firmware/control/yaw_rate_controller.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* YawRateController::Params::validate(const RobotParams& robot) const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (robot.validate() != nullptr) return "robot";
  if (!positive_finite(kp_per_s)) return "kp_per_s";
  if (!non_negative_finite(ki_per_s2)) return "ki_per_s2";
  if (!positive_finite(max_integral_rad)) return "max_integral_rad";
  return nullptr;
}

YawRateController::YawRateController(const RobotParams& robot, const Params& params)
    : p_(params), c_w_(robot.c_w), yaw_(YawTermsT<float>::from(robot)) {}

YawCommand YawRateController::update(const Input& in) {
  YawCommand out;
  if (!p_.enabled) return out;
  if (!std::isfinite(in.yaw_rate_ref_radps) || !std::isfinite(in.yaw_accel_ref_radps2) ||
      !std::isfinite(in.yaw_rate_radps) || !std::isfinite(in.theta_b_rad)) {
    return out;  // no turn on a bad number; balance is unaffected
  }
  const float e = in.yaw_rate_ref_radps - in.yaw_rate_radps;
  if (!in.clipped) {
    const float bound = p_.max_integral_rad;
    const float next = integral_rad_ + p_.dt_s * e;
    integral_rad_ = next > bound ? bound : (next < -bound ? -bound : next);
  }
  const float sb = std::sin(in.theta_b_rad);
  const float j = yaw_.j0 + yaw_.j_pitch * sb * sb;
  const float accel =
      in.yaw_accel_ref_radps2 + p_.kp_per_s * e + p_.ki_per_s2 * integral_rad_;
  out.diff_torque_nm =
      j / yaw_.k_track * accel + c_w_ * yaw_.k_track * in.yaw_rate_ref_radps;
  out.rate_error_radps = e;
  return out;
}

}  // namespace twip
