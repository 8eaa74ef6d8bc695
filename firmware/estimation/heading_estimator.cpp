#include "firmware/estimation/heading_estimator.hpp"

#include <cmath>

#include "firmware/loop/clamp_abs.hpp"
#include "firmware/loop/param_checks.hpp"

namespace twip {
namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

const char* HeadingEstimator::Params::validate(const RobotParams& robot) const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (robot.validate() != nullptr) return "robot";
  if (!positive_finite(bias_tau_s)) return "bias_tau_s";
  if (!non_negative_finite(max_bias_radps)) return "max_bias_radps";
  if (!positive_finite(max_innovation_radps)) return "max_innovation_radps";
  return nullptr;
}

HeadingEstimate HeadingEstimator::update(const Input& in) {
  const bool wheels = in.wheels_valid && std::isfinite(in.wheel_dphi_radps[0]) &&
                      std::isfinite(in.wheel_dphi_radps[1]);
  const bool imu = in.imu_valid && std::isfinite(in.gyro_radps[0]) &&
                   std::isfinite(in.gyro_radps[2]) && std::isfinite(in.theta_b_rad);
  const float previous_rate = est_.yaw_rate_radps;
  if (wheels) {
    est_.wheel_yaw_rate_radps =
        r_m_ * (in.wheel_dphi_radps[1] - in.wheel_dphi_radps[0]) / track_m_;
  }
  if (imu) {
    const float vertical = (in.gyro_radps[2] - calibrated_z_radps_) * std::cos(in.theta_b_rad) -
                           (in.gyro_radps[0] - calibrated_x_radps_) * std::sin(in.theta_b_rad);
    if (wheels) {
      const float innovation =
          clamp_abs(vertical - est_.wheel_yaw_rate_radps - est_.gyro_bias_radps, p_.max_innovation_radps);
      est_.gyro_bias_radps =
          clamp_abs(est_.gyro_bias_radps + p_.dt_s / p_.bias_tau_s * innovation, p_.max_bias_radps);
    }
    est_.yaw_rate_radps = vertical - est_.gyro_bias_radps;
  } else if (wheels) {
    est_.yaw_rate_radps = est_.wheel_yaw_rate_radps;
  }
  float heading = est_.heading_rad + 0.5f * p_.dt_s * (previous_rate + est_.yaw_rate_radps);
  if (heading > kPi) heading -= 2.0f * kPi;
  if (heading <= -kPi) heading += 2.0f * kPi;
  est_.heading_rad = heading;
  return est_;
}

}  // namespace twip
