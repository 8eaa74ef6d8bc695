#include "firmware/control/speed_ring.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* SpeedRing::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(low_s) || low_s < dt_s) return "low_s";
  if (!positive_finite(high_s) || high_s < dt_s || high_s >= low_s) return "high_s";
  if (!positive_finite(window_s) || window_s < dt_s) return "window_s";
  if (!positive_finite(ring_mps)) return "ring_mps";
  return nullptr;
}

void SpeedRing::reset() {
  slow_ = band_ = ms_ = 0.0f;
  authority_ = 1.0f;
}

float SpeedRing::update(float speed_error_mps, bool hold) {
  if (!std::isfinite(speed_error_mps)) return authority_;
  if (hold) {
    slow_ = speed_error_mps;
    band_ = ms_ = 0.0f;
    authority_ = 1.0f;
    return authority_;
  }
  slow_ += (speed_error_mps - slow_) * k_low_;
  band_ += ((speed_error_mps - slow_) - band_) * k_high_;
  ms_ += (band_ * band_ - ms_) * k_window_;
  const float q = ms_ * inv_ring2_;
  const float q2 = q * q;
  authority_ = 1.0f / (1.0f + q2 * q2);
  return authority_;
}

float SpeedRing::rms_mps() const { return std::sqrt(ms_); }

}  // namespace twip
