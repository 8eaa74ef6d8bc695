#include "firmware/estimation/wheel_odometry.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* WheelOdometry::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (counts_per_rev <= 0) return "counts_per_rev";
  if (!(count_gain_radps > 0.0f) || !(count_gain_radps * dt_s < 0.5f)) return "count_gain_radps";
  return nullptr;
}

WheelOdometry::WheelOdometry(const Params& params)
    : params_(params),
      rad_per_count_(2.0f * 3.14159265358979f / static_cast<float>(params.counts_per_rev)) {}

void WheelOdometry::reset() {
  last_count_ = {};
  counts_sum_ = 0;
  lead_rad_ = 0.0f;
  est_ = WheelOdometryEstimate{};
  primed_ = false;
  rejected_ = 0;
}

namespace {

// Signed difference modulo 2^32: well defined for any pair, exact while |step| < 2^31.
int32_t wrapped_step(int32_t now, int32_t before) {
  const uint32_t d = static_cast<uint32_t>(now) - static_cast<uint32_t>(before);
  return d <= 0x7FFFFFFFu ? static_cast<int32_t>(d) : -static_cast<int32_t>(~d) - 1;
}

}  // namespace

WheelOdometryEstimate WheelOdometry::update(const std::array<WheelSample, kWheelCount>& wheels,
                                            float theta_b_rad, float dtheta_b_radps) {
  if (!std::isfinite(theta_b_rad) || !std::isfinite(dtheta_b_radps)) {
    ++rejected_;
    est_.valid = false;
    return est_;
  }
  int64_t step_sum = 0;
  float v_driver = 0.0f;
  bool driver_finite = true;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    if (primed_) {
      step_sum += wrapped_step(wheels[i].count, last_count_[i]);
    } else {
      counts_sum_ += wheels[i].count % params_.counts_per_rev;
    }
    last_count_[i] = wheels[i].count;
    driver_finite = driver_finite && std::isfinite(wheels[i].velocity_radps);
    v_driver += wheels[i].velocity_radps / static_cast<float>(kWheelCount);
  }
  counts_sum_ += step_sum;
  if (params_.use_driver_velocity && !driver_finite) ++rejected_;
  // A non-finite driver velocity is replaced by the last rate for this tick.
  const float feed = !params_.use_driver_velocity ? 0.0f
                     : driver_finite              ? v_driver
                                                  : est_.dphi_radps;

  float rate = feed;
  if (primed_) {
    // Mean of the two wheels; one tick's step is small, so the float conversion is exact.
    lead_rad_ -= 0.5f * rad_per_count_ * static_cast<float>(step_sum);
    rate = feed - params_.count_gain_radps * lead_rad_;
    lead_rad_ += params_.dt_s * rate;
  }
  primed_ = true;

  const int64_t cpr2 = 2 * static_cast<int64_t>(params_.counts_per_rev);
  const int64_t turns = counts_sum_ / cpr2;  // whole revolutions of the mean wheel
  const int64_t rest = counts_sum_ - turns * cpr2;
  est_.phi_rad = 2.0f * 3.14159265358979f * static_cast<float>(turns) +
                 0.5f * rad_per_count_ * static_cast<float>(rest);
  est_.dphi_radps = rate;
  est_.theta_w_rad = est_.phi_rad + theta_b_rad;
  est_.dtheta_w_radps = rate + dtheta_b_radps;
  est_.valid = true;
  return est_;
}

}  // namespace twip
