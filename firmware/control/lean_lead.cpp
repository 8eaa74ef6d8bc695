#include "firmware/control/lean_lead.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* LeanLead::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!(lead_s >= 0.0f && lead_s <= 1.0f)) return "lead_s";
  if (!positive_finite(filter_s) || filter_s < dt_s) return "filter_s";
  if (!(max_lead_rad >= 0.0f && max_lead_rad <= 0.1f)) return "max_lead_rad";
  if (ring.validate() != nullptr || ring.dt_s != dt_s) return "ring";
  return nullptr;
}

float LeanLead::update(float theta_rad, float speed_error_mps, bool hold) {
  const float authority = ring_.update(speed_error_mps, hold);
  if (!std::isfinite(theta_rad)) return 0.0f;
  if (hold) {
    lag1_ = lag2_ = theta_rad;
    return 0.0f;
  }
  const float step = p_.dt_s / p_.filter_s;
  lag1_ += (theta_rad - lag1_) * step;
  lag2_ += (lag1_ - lag2_) * step;
  // lag1 - lag2 = theta filter_s s / (1 + filter_s s)^2: times lead_s / filter_s the lead.
  return authority * std::clamp(gain_ * (lag1_ - lag2_), -p_.max_lead_rad, p_.max_lead_rad);
}

}  // namespace twip
