#include "firmware/app/imu_plausibility.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip::app {

const char* ImuPlausibility::Params::validate() const {
  if (!positive_finite(max_gyro_step_radps)) return "max_gyro_step_radps";
  if (!positive_finite(max_gyro_step_other_radps)) return "max_gyro_step_other_radps";
  if (!positive_finite(max_accel_step_mps2)) return "max_accel_step_mps2";
  if (reanchor_samples < 1u) return "reanchor_samples";
  return nullptr;
}

bool ImuPlausibility::jumped(const ImuSample& s) const {
  for (int i = 0; i < 3; ++i) {
    const float limit = i == 1 ? params_.max_gyro_step_radps : params_.max_gyro_step_other_radps;  // y: pitch
    if (std::fabs(s.gyro_radps[i] - reference_.gyro_radps[i]) > limit) return true;
    if (std::fabs(s.accel_mps2[i] - reference_.accel_mps2[i]) > params_.max_accel_step_mps2) return true;
  }
  return false;
}

ImuSample ImuPlausibility::check(const ImuSample& sample) {
  if (!sample.fresh) return sample;
  ImuSample out = sample;
  const bool same = have_previous_ && sample.gyro_radps == previous_.gyro_radps && sample.accel_mps2 == previous_.accel_mps2;
  identical_ = same ? identical_ + 1u : 0u;
  previous_ = sample;
  have_previous_ = true;
  if (identical_ > params_.max_identical_samples) {
    ++stuck_samples_;
    out.fresh = false;
    return out;
  }
  if (!have_reference_) {
    have_reference_ = true;
    reference_ = sample;
    return out;
  }
  // A NaN is no jump here: the supervisor faults on it as a non-finite input.
  if (jumped(sample) && rejected_in_row_ < params_.reanchor_samples) {
    ++jump_samples_;
    ++rejected_in_row_;
    out.fresh = false;
    return out;
  }
  rejected_in_row_ = 0;
  reference_ = sample;
  return out;
}

}  // namespace twip::app
