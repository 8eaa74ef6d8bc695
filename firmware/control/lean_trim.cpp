#include "firmware/control/lean_trim.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* LeanTrim::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(tau_s) || tau_s < dt_s) return "tau_s";
  if (!(max_trim_rad >= 0.0f && max_trim_rad <= 0.3f)) return "max_trim_rad";
  if (fit.validate() != nullptr || fit.dt_s != dt_s) return "fit";
  return nullptr;
}

float LeanTrim::update(float theta_b_rad, float theta_eq_rad, float dtheta_b_radps, float speed_error_mps,
                       bool saturated, bool learn_scale) {
  if (saturated || !std::isfinite(theta_b_rad - theta_eq_rad) || !std::isfinite(dtheta_b_radps) ||
      !std::isfinite(speed_error_mps))
    return trim_rad_;
  fit_.update(theta_b_rad, theta_eq_rad, dtheta_b_radps, speed_error_mps, learn_scale);
  const float unscaled_rad = theta_b_rad - theta_eq_rad * (1.0f + fit_.scale());
  trim_rad_ += (std::clamp(unscaled_rad, -p_.max_trim_rad, p_.max_trim_rad) - trim_rad_) * (p_.dt_s / p_.tau_s);
  return trim_rad_;
}

}  // namespace twip
