#include "sim_host/plant/sensors/wheel_encoder_model.hpp"

#include <cmath>
#include <numbers>

namespace twip::sim {

const char* WheelEncoderModel::Params::validate() const {
  if (counts_per_rev <= 0) return "counts_per_rev";
  if (!(velocity_noise_radps >= 0.0) || !std::isfinite(velocity_noise_radps)) return "velocity_noise_radps";
  if (!(velocity_filter_tau_s >= 0.0) || !std::isfinite(velocity_filter_tau_s)) return "velocity_filter_tau_s";
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) return "sample_period_s";
  return nullptr;
}

WheelEncoderModel::WheelEncoderModel(const Params& params, uint64_t seed) : params_(params) {
  reset(seed);
}

void WheelEncoderModel::reset(uint64_t seed) {
  noise_.reset(seed);
  velocity_filtered_ = 0.0;
  last_count_ = params_.initial_count;
  primed_ = false;
}

WheelSample WheelEncoderModel::update(const PlantState& state, double yaw_lead_rad,
                                      double yaw_lead_radps) {
  const double phi = (state.theta_w - state.theta_b) + yaw_lead_rad;
  const double revs = phi / (2.0 * std::numbers::pi);
  // Beyond +-2^62 counts (or NaN) the plant has failed already; hold the last count.
  const double ticks = std::floor(revs * static_cast<double>(params_.counts_per_rev));
  if (std::isfinite(ticks) && std::fabs(ticks) < 0x1.0p62) {
    const auto wide = static_cast<uint64_t>(static_cast<int64_t>(ticks)) +
                      static_cast<uint64_t>(static_cast<int64_t>(params_.initial_count));
    last_count_ = static_cast<int32_t>(static_cast<uint32_t>(wide));  // modulo 2^32, like the counter
  }

  const double dphi = (state.dtheta_w - state.dtheta_b) + yaw_lead_radps;
  const double measured = dphi + params_.velocity_noise_radps * noise_.next();
  if (!primed_) {
    velocity_filtered_ = measured;
    primed_ = true;
  } else {
    const double dt = params_.sample_period_s;
    velocity_filtered_ += dt / (params_.velocity_filter_tau_s + dt) * (measured - velocity_filtered_);
  }

  WheelSample sample;
  sample.count = last_count_;
  sample.velocity_radps = static_cast<float>(velocity_filtered_);
  sample.fresh = true;
  sample.driver_fault = false;
  return sample;
}

}  // namespace twip::sim
