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
  return nullptr;
}

float LeanTrim::update(float offset_rad, bool saturated) {
  if (!saturated && std::isfinite(offset_rad)) {
    const float e = std::clamp(offset_rad, -p_.max_trim_rad, p_.max_trim_rad);
    trim_rad_ += (e - trim_rad_) * (p_.dt_s / p_.tau_s);
  }
  return trim_rad_;
}

}  // namespace twip
