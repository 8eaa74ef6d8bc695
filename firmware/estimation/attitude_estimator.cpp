#include "firmware/estimation/attitude_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

namespace {

constexpr float kPi = 3.14159265358979f;

float wrap_pi(float a) {
  if (a > kPi) return a - 2.0f * kPi;
  if (a < -kPi) return a + 2.0f * kPi;
  return a;
}

}  // namespace

const char* AttitudeEstimator::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(kp_radps)) return "kp_radps";
  if (!non_negative_finite(ki_radps2)) return "ki_radps2";
  if (!positive_finite(kp_roll_radps)) return "kp_roll_radps";
  if (!non_negative_finite(ki_roll_radps2)) return "ki_roll_radps2";
  if (!positive_finite(kp_rest_radps)) return "kp_rest_radps";
  if (!non_negative_finite(ki_rest_radps2)) return "ki_rest_radps2";
  // Forward-Euler stability of the correction loop needs kp dt well below 1.
  if (kp_roll_radps * dt_s > 0.1f) return "kp_roll_radps";
  if (std::max(kp_radps, kp_rest_radps) * dt_s > 0.1f) return "kp_rest_radps";
  if (!positive_finite(accel_norm_tol_mps2)) return "accel_norm_tol_mps2";
  if (!positive_finite(max_error_rad)) return "max_error_rad";
  if (!std::isfinite(imu_height_m)) return "imu_height_m";
  if (!positive_finite(rest_rate_radps)) return "rest_rate_radps";
  if (!positive_finite(rest_norm_tol_mps2)) return "rest_norm_tol_mps2";
  if (!non_negative_finite(rest_dwell_s)) return "rest_dwell_s";
  if (!non_negative_finite(rest_filter_s)) return "rest_filter_s";
  if (!non_negative_finite(startup_s)) return "startup_s";
  if (!positive_finite(max_bias_radps)) return "max_bias_radps";
  return nullptr;
}

AttitudeEstimator::AttitudeEstimator(const Params& params, float g_mps2) : params_(params), g_mps2_(g_mps2) {}

void AttitudeEstimator::reset() {
  est_ = AttitudeEstimate{};
  rest_time_s_ = 0.0f;
  rest_rate_lp_ = 0.0f;
  rest_excess_lp_ = 0.0f;
  startup_left_s_ = 0.0f;
  last_rate_radps_ = 0.0f;
  last_roll_rate_radps_ = 0.0f;
  initialised_ = false;
  bias_calibrated_ = false;
  yaw_gyro_bias_radps_ = 0.0f;
  rejected_ = 0;
}

AttitudeEstimator::RollTrig AttitudeEstimator::roll_trig() const {
  return {std::sin(est_.roll_rad), std::cos(est_.roll_rad)};
}

float AttitudeEstimator::pitch_rate(const ImuSample& imu, const RollTrig& roll) const {
  return (imu.gyro_radps[1] - est_.gyro_bias_radps) * roll.c - (imu.gyro_radps[2] - yaw_gyro_bias_radps_) * roll.s;
}

AttitudeEstimator::Rates AttitudeEstimator::euler_rates(const ImuSample& imu, const RollTrig& roll) const {
  const float wx = imu.gyro_radps[0] - est_.roll_gyro_bias_radps;
  const float wy = imu.gyro_radps[1] - est_.gyro_bias_radps;
  const float wz = imu.gyro_radps[2] - yaw_gyro_bias_radps_;
  const float sp = roll.s, cp = roll.c;
  const float ct = std::cos(est_.theta_b_rad);
  // The rate about the vertical, seen as (w_y sin phi + w_z cos phi) = dpsi cos th on the
  // pitched, unrolled z; near +-90 deg of pitch dpsi is not observable and is taken as 0.
  const float yaw_cos = wy * sp + wz * cp;
  const bool upright = std::fabs(ct) > 0.1f;
  return {pitch_rate(imu, roll), wx + (upright ? yaw_cos * std::sin(est_.theta_b_rad) / ct : 0.0f),
          upright ? yaw_cos / ct : 0.0f};
}

// Pitch and roll seen by the accelerometer once the known acceleration of the sensor is
// removed, and the weight they deserve. Known acceleration in the pitched, unrolled frame
// (x along the body's forward axis, y horizontal to the left, z up the body in the pitch
// plane): (ap cos(th + slope) + d ddth, v dpsi, ap sin(th + slope) - d dth^2), then rolled
// by phi onto the body axes: (a_x, a_y cos phi + a_z sin phi, -a_y sin phi + a_z cos phi).
AttitudeEstimator::AccelReading AttitudeEstimator::accel_attitude(const Input& in, const Rates& rates,
                                                                   const RollTrig& roll) const {
  float ap = in.path_accel_mps2;
  float ddth = in.pitch_accel_radps2;
  float slope = in.slope_rad;
  float v = in.path_speed_mps;
  if (!std::isfinite(ap) || !std::isfinite(ddth) || !std::isfinite(slope)) ap = ddth = slope = 0.0f;
  if (!std::isfinite(v)) v = 0.0f;
  const float th = est_.theta_b_rad;
  const float sp = roll.s, cp = roll.c;
  const float w = rates.pitch_radps;
  const float d = params_.imu_height_m;
  const float ax = ap * std::cos(th + slope) + d * ddth;
  const float ay = v * rates.yaw_radps;
  const float az = ap * std::sin(th + slope) - d * w * w;
  const float gx = in.imu.accel_mps2[0] - ax;
  const float gy = in.imu.accel_mps2[1] - (ay * cp + az * sp);
  const float gz = in.imu.accel_mps2[2] - (-ay * sp + az * cp);
  const float excess = std::fabs(std::sqrt(gx * gx + gy * gy + gz * gz) - g_mps2_);
  return {std::atan2(-gx, gy * sp + gz * cp), std::atan2(gy, gz), excess,
          std::clamp(1.0f - excess / params_.accel_norm_tol_mps2, 0.0f, 1.0f)};
}

void AttitudeEstimator::set_gyro_bias(const std::array<float, 3>& bias_radps) {
  for (float b : bias_radps)
    if (!std::isfinite(b)) return;
  est_.roll_gyro_bias_radps = std::clamp(bias_radps[0], -params_.max_bias_radps, params_.max_bias_radps);
  est_.gyro_bias_radps = std::clamp(bias_radps[1], -params_.max_bias_radps, params_.max_bias_radps);
  yaw_gyro_bias_radps_ = std::clamp(bias_radps[2], -params_.max_bias_radps, params_.max_bias_radps);
  bias_calibrated_ = true;
}

AttitudeEstimate AttitudeEstimator::update(const Input& in) {
  const float dt = params_.dt_s;
  const ImuSample& imu = in.imu;
  bool finite = true;
  for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(imu.gyro_radps[i]) && std::isfinite(imu.accel_mps2[i]);
  if (!imu.fresh || !finite) {
    // Hold the last rates over the gap; the supervisor decides when a gap is a fault.
    if (!finite && imu.fresh) ++rejected_;
    if (initialised_) {
      est_.theta_b_rad = wrap_pi(est_.theta_b_rad + dt * last_rate_radps_);
      est_.roll_rad = wrap_pi(est_.roll_rad + dt * last_roll_rate_radps_);
    }
    est_.valid = false;
    est_.accel_weight = 0.0f;
    return est_;
  }

  if (!initialised_) {
    // Pitch and roll from the first sample's specific force: start the roll there so the
    // first accelerometer pitch below is read at the right roll.
    est_.roll_rad = std::atan2(imu.accel_mps2[1], imu.accel_mps2[2]);
  }
  const RollTrig roll = roll_trig();
  const Rates rates = euler_rates(imu, roll);
  const AccelReading acc = accel_attitude(in, rates, roll);
  if (!initialised_) {
    est_.theta_b_rad = acc.theta_rad;
    est_.roll_rad = acc.roll_rad;
    last_rate_radps_ = rates.pitch_radps;
    last_roll_rate_radps_ = rates.roll_radps;
    startup_left_s_ = params_.startup_s;
    initialised_ = true;
  }

  // Stillness is judged on low-passed values, so single noisy samples do not restart the dwell.
  const float lp = dt / (params_.rest_filter_s + dt);
  rest_rate_lp_ += lp * (rates.pitch_radps - rest_rate_lp_);
  rest_excess_lp_ += lp * (acc.norm_excess_mps2 - rest_excess_lp_);
  const bool still = in.motors_off && std::fabs(rest_rate_lp_) < params_.rest_rate_radps &&
                     rest_excess_lp_ < params_.rest_norm_tol_mps2;
  rest_time_s_ = still ? std::min(rest_time_s_ + dt, params_.rest_dwell_s) : 0.0f;
  const bool at_rest = still && rest_time_s_ >= params_.rest_dwell_s;
  const bool starting = startup_left_s_ > 0.0f;
  startup_left_s_ = std::max(startup_left_s_ - dt, 0.0f);
  const bool rest_gains = at_rest || starting;
  const float kp = rest_gains ? params_.kp_rest_radps : params_.kp_radps;
  const float kp_roll = rest_gains ? params_.kp_rest_radps : params_.kp_roll_radps;
  const float ki_rest = bias_calibrated_ ? 0.0f : params_.ki_rest_radps2;
  const float ki = at_rest ? ki_rest : starting ? 0.0f : params_.ki_radps2;
  const float ki_roll = at_rest ? ki_rest : starting ? 0.0f : params_.ki_roll_radps2;

  const auto error = [&](float measured, float estimate) {
    return acc.weight * std::clamp(wrap_pi(measured - estimate), -params_.max_error_rad, params_.max_error_rad);
  };
  const float err = error(acc.theta_rad, est_.theta_b_rad);
  const float err_roll = error(acc.roll_rad, est_.roll_rad);
  est_.theta_b_rad = wrap_pi(est_.theta_b_rad + dt * (0.5f * (rates.pitch_radps + last_rate_radps_) + kp * err));
  est_.roll_rad = wrap_pi(est_.roll_rad + dt * (0.5f * (rates.roll_radps + last_roll_rate_radps_) + kp_roll * err_roll));
  last_rate_radps_ = rates.pitch_radps;
  last_roll_rate_radps_ = rates.roll_radps;
  const auto learn = [&](float bias, float gain, float e) {
    return std::clamp(bias - dt * gain * e, -params_.max_bias_radps, params_.max_bias_radps);
  };
  est_.gyro_bias_radps = learn(est_.gyro_bias_radps, ki, err);
  est_.roll_gyro_bias_radps = learn(est_.roll_gyro_bias_radps, ki_roll, err_roll);
  est_.dtheta_b_radps = pitch_rate(imu, roll_trig());
  est_.accel_weight = acc.weight;
  est_.accel_theta_rad = acc.theta_rad;
  est_.accel_roll_rad = acc.roll_rad;
  est_.at_rest = at_rest;
  est_.valid = true;
  return est_;
}

}  // namespace twip
