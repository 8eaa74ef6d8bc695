#include "firmware/control/lean_scale_fit.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* LeanScaleFit::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(noise_rad2s)) return "noise_rad2s";
  if (!positive_finite(memory_s) || memory_s < dt_s) return "memory_s";
  if (!positive_finite(offset_sd_rad) || offset_sd_rad > 0.3f) return "offset_sd_rad";
  if (!positive_finite(scale_sd) || scale_sd > 2.0f) return "scale_sd";
  if (!positive_finite(static_pitch_rate_radps)) return "static_pitch_rate_radps";
  if (!positive_finite(static_speed_error_mps)) return "static_speed_error_mps";
  if (!(min_scale >= -0.9f && min_scale <= 0.0f)) return "min_scale";
  if (!(max_scale >= 0.0f && max_scale <= 2.0f)) return "max_scale";
  return nullptr;
}

LeanScaleFit::LeanScaleFit(const Params& params) : p_(params) { reset(); }

void LeanScaleFit::reset() {
  x_.setZero();
  cov_ = Eigen::Vector2f(p_.offset_sd_rad * p_.offset_sd_rad, p_.scale_sd * p_.scale_sd).asDiagonal();
}

void LeanScaleFit::update(float theta_b_rad, float theta_eq_rad, float dtheta_b_radps, float speed_error_mps,
                          bool learn_scale) {
  const float y = theta_b_rad - theta_eq_rad;
  if (!std::isfinite(y) || !std::isfinite(theta_eq_rad) || !std::isfinite(dtheta_b_radps) ||
      !std::isfinite(speed_error_mps))
    return;
  // Random walks: each state drifts by one static residual's sd (sqrt(noise / memory)) per
  // memory_s; the scale's in units of a 0.1 rad lean.
  const float q = p_.noise_rad2s / (p_.memory_s * p_.memory_s) * p_.dt_s;
  cov_(0, 0) += q;
  if (learn_scale) cov_(1, 1) += q / (0.1f * 0.1f);
  const float rate = dtheta_b_radps / p_.static_pitch_rate_radps;
  const float speed = speed_error_mps / p_.static_speed_error_mps;
  const float r = p_.noise_rad2s / p_.dt_s * (1.0f + rate * rate + speed * speed);
  const Eigen::RowVector2f h(1.0f, learn_scale ? theta_eq_rad : 0.0f);
  const float s = (h * cov_ * h.transpose())(0, 0) + r;
  const Eigen::Vector2f k = cov_ * h.transpose() / s;
  // Joseph form: (I - K H) P (I - K H)^T + K R K^T stays a covariance in float.
  const Eigen::Matrix2f a = Eigen::Matrix2f::Identity() - k * h;
  cov_ = a * cov_ * a.transpose() + k * r * k.transpose();
  x_ += k * (y - x_(0) - x_(1) * theta_eq_rad);
}

float LeanScaleFit::scale() const { return std::clamp(x_(1), p_.min_scale, p_.max_scale); }

}  // namespace twip
