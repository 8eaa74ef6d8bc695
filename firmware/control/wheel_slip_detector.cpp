#include "firmware/control/wheel_slip_detector.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* WheelSlipDetector::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(threshold_radps)) return "threshold_radps";
  if (!non_negative_finite(hold_s)) return "hold_s";
  return nullptr;
}

bool WheelSlipDetector::update(float yaw_mismatch_radps, bool valid) {
  if (valid && std::fabs(yaw_mismatch_radps) > p_.threshold_radps) {
    hold_left_s_ = p_.hold_s + p_.dt_s;
  } else if (hold_left_s_ > 0.0f) {
    hold_left_s_ -= p_.dt_s;
  }
  return hold_left_s_ > 0.5f * p_.dt_s;
}

}  // namespace twip
