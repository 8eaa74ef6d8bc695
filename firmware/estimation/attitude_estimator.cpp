#include "firmware/estimation/attitude_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace twip {

namespace {

constexpr float kPi = 3.14159265358979f;

bool positive_finite(float v) { return v > 0.0f && std::isfinite(v); }

float wrap_pi(float a) {
  if (a > kPi) return a - 2.0f * kPi;
  if (a < -kPi) return a + 2.0f * kPi;
  return a;
}

}  // namespace

const char* AttitudeEstimator::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(g_mps2)) return "g_mps2";
  if (!positive_finite(kp_radps)) return "kp_radps";
  if (!(ki_radps2 >= 0.0f) || !std::isfinite(ki_radps2)) return "ki_radps2";
  if (!positive_finite(kp_rest_radps)) return "kp_rest_radps";
  if (!(ki_rest_radps2 >= 0.0f) || !std::isfinite(ki_rest_radps2)) return "ki_rest_radps2";
  // Forward-Euler stability of the correction loop needs kp dt well below 1.
  if (std::max(kp_radps, kp_rest_radps) * dt_s > 0.1f) return "kp_rest_radps";
  if (!positive_finite(accel_norm_tol_mps2)) return "accel_norm_tol_mps2";
  if (!positive_finite(max_error_rad)) return "max_error_rad";
  if (!std::isfinite(imu_height_m)) return "imu_height_m";
  if (!positive_finite(rest_rate_radps)) return "rest_rate_radps";
  if (!positive_finite(rest_norm_tol_mps2)) return "rest_norm_tol_mps2";
  if (!(rest_dwell_s >= 0.0f) || !std::isfinite(rest_dwell_s)) return "rest_dwell_s";
  if (!(rest_filter_s >= 0.0f) || !std::isfinite(rest_filter_s)) return "rest_filter_s";
  if (!(startup_s >= 0.0f) || !std::isfinite(startup_s)) return "startup_s";
  if (!positive_finite(max_bias_radps)) return "max_bias_radps";
  return nullptr;
}

AttitudeEstimator::AttitudeEstimator(const Params& params) : params_(params) {}

void AttitudeEstimator::reset() {
  est_ = AttitudeEstimate{};
  rest_time_s_ = 0.0f;
  rest_rate_lp_ = 0.0f;
  rest_excess_lp_ = 0.0f;
  startup_left_s_ = 0.0f;
  last_rate_radps_ = 0.0f;
  initialised_ = false;
  bias_calibrated_ = false;
  rejected_ = 0;
}

// Pitch seen by the accelerometer once the known acceleration of the sensor is removed, and
// the weight it deserves. Body axes in the world: forward e_f = (cos th, -sin th), up
// e_b = (sin th, cos th); specific force f = R^T (a + g z), so gravity alone reads
// (-g sin th, g cos th) on (x, z).
AttitudeEstimator::AccelReading AttitudeEstimator::accel_pitch(const Input& in) const {
  float ap = in.path_accel_mps2;
  float ddth = in.pitch_accel_radps2;
  float slope = in.slope_rad;
  if (!std::isfinite(ap) || !std::isfinite(ddth) || !std::isfinite(slope)) ap = ddth = slope = 0.0f;
  const float th = est_.theta_b_rad;
  const float w = in.imu.gyro_radps[1] - est_.gyro_bias_radps;
  const float d = params_.imu_height_m;
  const float ax = ap * std::cos(th + slope) + d * ddth;
  const float az = ap * std::sin(th + slope) - d * w * w;
  const float gx = in.imu.accel_mps2[0] - ax;
  const float gz = in.imu.accel_mps2[2] - az;
  const float excess = std::fabs(std::sqrt(gx * gx + gz * gz) - params_.g_mps2);
  return {std::atan2(-gx, gz), excess,
          std::clamp(1.0f - excess / params_.accel_norm_tol_mps2, 0.0f, 1.0f)};
}

void AttitudeEstimator::set_gyro_bias(float bias_radps) {
  if (!std::isfinite(bias_radps)) return;
  est_.gyro_bias_radps = std::clamp(bias_radps, -params_.max_bias_radps, params_.max_bias_radps);
  bias_calibrated_ = true;
}

AttitudeEstimate AttitudeEstimator::update(const Input& in) {
  const float dt = params_.dt_s;
  const ImuSample& imu = in.imu;
  const bool finite = std::isfinite(imu.gyro_radps[1]) && std::isfinite(imu.accel_mps2[0]) &&
                      std::isfinite(imu.accel_mps2[2]);
  if (!imu.fresh || !finite) {
    // Hold the last rate over the gap; the supervisor decides when a gap is a fault.
    if (!finite && imu.fresh) ++rejected_;
    if (initialised_) est_.theta_b_rad = wrap_pi(est_.theta_b_rad + dt * last_rate_radps_);
    est_.valid = false;
    est_.accel_weight = 0.0f;
    return est_;
  }

  const AccelReading acc = accel_pitch(in);
  const float rate = imu.gyro_radps[1] - est_.gyro_bias_radps;
  if (!initialised_) {
    est_.theta_b_rad = acc.theta_rad;
    last_rate_radps_ = rate;
    startup_left_s_ = params_.startup_s;
    initialised_ = true;
  }

  // Stillness is judged on low-passed values, so single noisy samples do not restart the dwell.
  const float lp = dt / (params_.rest_filter_s + dt);
  rest_rate_lp_ += lp * (rate - rest_rate_lp_);
  rest_excess_lp_ += lp * (acc.norm_excess_mps2 - rest_excess_lp_);
  const bool still = in.motors_off && std::fabs(rest_rate_lp_) < params_.rest_rate_radps &&
                     rest_excess_lp_ < params_.rest_norm_tol_mps2;
  rest_time_s_ = still ? std::min(rest_time_s_ + dt, params_.rest_dwell_s) : 0.0f;
  const bool at_rest = still && rest_time_s_ >= params_.rest_dwell_s;
  const bool starting = startup_left_s_ > 0.0f;
  startup_left_s_ = std::max(startup_left_s_ - dt, 0.0f);
  const float kp = (at_rest || starting) ? params_.kp_rest_radps : params_.kp_radps;
  const float ki_rest = bias_calibrated_ ? 0.0f : params_.ki_rest_radps2;
  const float ki = at_rest ? ki_rest : starting ? 0.0f : params_.ki_radps2;

  const float err = acc.weight * std::clamp(wrap_pi(acc.theta_rad - est_.theta_b_rad),
                                            -params_.max_error_rad, params_.max_error_rad);
  est_.theta_b_rad = wrap_pi(est_.theta_b_rad + dt * (0.5f * (rate + last_rate_radps_) + kp * err));
  last_rate_radps_ = rate;
  est_.gyro_bias_radps = std::clamp(est_.gyro_bias_radps - dt * ki * err, -params_.max_bias_radps,
                                    params_.max_bias_radps);
  est_.dtheta_b_radps = imu.gyro_radps[1] - est_.gyro_bias_radps;
  est_.accel_weight = acc.weight;
  est_.accel_theta_rad = acc.theta_rad;
  est_.at_rest = at_rest;
  est_.valid = true;
  return est_;
}

}  // namespace twip
