#include "firmware/app/encoder_monitor.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip::app {

namespace {
constexpr float kTwoPi = 6.28318530717959f;
}

const char* EncoderMonitor::Params::validate() const {
  if (!positive_finite(max_step_error_rad)) return "max_step_error_rad";
  if (!positive_finite(dt_s)) return "dt_s";
  if (counts_per_rev < 1) return "counts_per_rev";
  return nullptr;
}

EncoderMonitor::EncoderMonitor(const Params& params)
    : params_(params),
      max_error_counts_(params.max_step_error_rad / kTwoPi * static_cast<float>(params.counts_per_rev)) {}

void EncoderMonitor::skip_ticks(uint32_t ticks) {
  for (uint32_t& n : ticks_since_) n = (UINT32_MAX - n < ticks) ? UINT32_MAX : n + ticks;
}

void EncoderMonitor::check(std::array<WheelSample, kWheelCount>& wheels) {
  for (int w = 0; w < kWheelCount; ++w) {
    WheelSample& s = wheels[w];
    if (ticks_since_[w] < UINT32_MAX) ++ticks_since_[w];
    if (!s.fresh) continue;
    if (have_[w] && std::isfinite(s.velocity_radps)) {
      const auto moved = static_cast<int32_t>(static_cast<uint32_t>(s.count) - static_cast<uint32_t>(last_count_[w]));
      const float mean_rate = 0.5f * (s.velocity_radps + last_velocity_[w]);
      const float expected = mean_rate * params_.dt_s * static_cast<float>(ticks_since_[w]) / kTwoPi *
                             static_cast<float>(params_.counts_per_rev);
      if (std::fabs(static_cast<float>(moved) - expected) > max_error_counts_) {
        s.driver_fault = true;
        ++jumps_;
      }
    }
    have_[w] = std::isfinite(s.velocity_radps);
    last_count_[w] = s.count;
    last_velocity_[w] = s.velocity_radps;
    ticks_since_[w] = 0;
  }
}

}  // namespace twip::app
