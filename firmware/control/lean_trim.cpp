#include "firmware/control/lean_trim.hpp"

#include <algorithm>
#include <cmath>

namespace twip {

namespace {

bool positive_finite(float v) { return v > 0.0f && std::isfinite(v); }

}  // namespace

const char* LeanTrim::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(tau_s) || tau_s < dt_s) return "tau_s";
  if (!(max_trim_rad >= 0.0f && max_trim_rad <= 0.3f)) return "max_trim_rad";
  if (!positive_finite(scale_tau_s) || scale_tau_s < dt_s) return "scale_tau_s";
  if (!positive_finite(scale_norm_rad)) return "scale_norm_rad";
  if (!(min_scale >= -0.9f && min_scale <= 0.0f)) return "min_scale";
  if (!(max_scale >= 0.0f && max_scale <= 2.0f)) return "max_scale";
  return nullptr;
}

float LeanTrim::update(float theta_b_rad, float theta_eq_rad, bool saturated, bool learn_scale) {
  const float offset_rad = theta_b_rad - theta_eq_rad;
  const float unscaled_rad = offset_rad - scale_ * theta_eq_rad;
  if (saturated || !std::isfinite(unscaled_rad)) return trim_rad_;
  trim_rad_ += (std::clamp(unscaled_rad, -p_.max_trim_rad, p_.max_trim_rad) - trim_rad_) * (p_.dt_s / p_.tau_s);
  if (learn_scale) {
    const float e = offset_rad - trim_rad_ - scale_ * theta_eq_rad;
    const float norm = theta_eq_rad * theta_eq_rad + p_.scale_norm_rad * p_.scale_norm_rad;
    scale_ = std::clamp(scale_ + e * theta_eq_rad / norm * (p_.dt_s / p_.scale_tau_s), p_.min_scale, p_.max_scale);
  }
  return trim_rad_;
}

}  // namespace twip
