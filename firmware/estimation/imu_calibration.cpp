#include "firmware/estimation/imu_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* ImuCalibration::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  // Ten samples is the least that makes a spread worth judging.
  if (!positive_finite(window_s) || window_s < 10.0f * dt_s) return "window_s";
  if (min_windows < 1u) return "min_windows";
  if (!positive_finite(max_gyro_bias_radps)) return "max_gyro_bias_radps";
  if (!positive_finite(max_gravity_error_mps2)) return "max_gravity_error_mps2";
  if (!positive_finite(max_gyro_spread_radps)) return "max_gyro_spread_radps";
  if (!positive_finite(max_accel_spread_mps2)) return "max_accel_spread_mps2";
  return nullptr;
}

ImuCalibration::ImuCalibration(const Params& params, float g_mps2)
    : params_(params), g_mps2_(g_mps2), window_samples_(static_cast<uint32_t>(std::lround(params.window_s / params.dt_s))) {}

void ImuCalibration::reset() {
  result_ = ImuCalibrationResult{};
  restart_window();
}

void ImuCalibration::restart_window() {
  n_ = 0;
  mean_ = {};
  m2_ = {};
}

void ImuCalibration::finish_window() {
  const float inv = 1.0f / static_cast<float>(n_ - 1u);
  float gyro_spread = 0.0f;
  float accel_spread = 0.0f;
  bool gyro_plausible = true;
  for (int i = 0; i < 3; ++i) {
    gyro_spread = std::max(gyro_spread, std::sqrt(m2_[i] * inv));
    accel_spread = std::max(accel_spread, std::sqrt(m2_[3 + i] * inv));
    gyro_plausible = gyro_plausible && std::fabs(mean_[i]) <= params_.max_gyro_bias_radps;
  }
  const float norm = std::sqrt(mean_[3] * mean_[3] + mean_[4] * mean_[4] + mean_[5] * mean_[5]);
  result_.gravity_error_mps2 = norm - g_mps2_;
  result_.gyro_spread_radps = gyro_spread;
  result_.accel_spread_mps2 = accel_spread;
  result_.window_done = true;
  const uint32_t passed = result_.passed_windows;
  result_.passed_windows = 0;
  // Motion first: a moving robot's means say nothing about the sensor.
  if (gyro_spread > params_.max_gyro_spread_radps || accel_spread > params_.max_accel_spread_mps2) {
    result_.status = ImuCalibrationStatus::kMotion;
  } else if (!gyro_plausible) {
    result_.status = ImuCalibrationStatus::kGyroImplausible;
  } else if (std::fabs(result_.gravity_error_mps2) > params_.max_gravity_error_mps2) {
    result_.status = ImuCalibrationStatus::kGravityImplausible;
  } else {
    result_.status = ImuCalibrationStatus::kValid;
    result_.passed_windows = passed + 1u;
    for (int i = 0; i < 3; ++i) {
      result_.gyro_bias_radps[i] = mean_[i];
      result_.accel_mean_mps2[i] = mean_[3 + i];
    }
  }
  result_.armable = result_.passed_windows >= params_.min_windows;
  restart_window();
}

const ImuCalibrationResult& ImuCalibration::update(const ImuSample& imu, bool motors_off) {
  result_.window_done = false;
  if (!motors_off) {
    // Calibration is a standstill measurement: once the motors run the next arming needs a
    // fresh one (the window cut here is incomplete evidence). The last result stays readable.
    restart_window();
    result_.passed_windows = 0;
    result_.armable = false;
    result_.progress = 0.0f;
    return result_;
  }
  bool finite = true;
  for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(imu.gyro_radps[i]) && std::isfinite(imu.accel_mps2[i]);
  if (!imu.fresh || !finite) return result_;
  ++n_;
  const float inv_n = 1.0f / static_cast<float>(n_);
  for (int i = 0; i < 6; ++i) {
    const float v = i < 3 ? imu.gyro_radps[i] : imu.accel_mps2[i - 3];
    const float d = v - mean_[i];
    mean_[i] += d * inv_n;
    m2_[i] += d * (v - mean_[i]);
  }
  if (n_ >= window_samples_) finish_window();
  result_.progress = static_cast<float>(n_) / static_cast<float>(window_samples_);
  return result_;
}

}  // namespace twip
