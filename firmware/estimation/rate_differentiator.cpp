#include "firmware/estimation/rate_differentiator.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* RateDifferentiator::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!non_negative_finite(tau_s)) return "tau_s";
  return nullptr;
}

RateDifferentiator::RateDifferentiator(const Params& params)
    : params_(params), gain_(params.dt_s / (params.tau_s + params.dt_s)) {}

void RateDifferentiator::reset() {
  out_ = Output{};
  primed_ = false;
}

RateDifferentiator::Output RateDifferentiator::update(float sample) {
  if (!std::isfinite(sample)) return out_;
  if (!primed_) {
    out_ = Output{sample, 0.0f};
    primed_ = true;
    return out_;
  }
  const float step = gain_ * (sample - out_.value);
  out_.value += step;
  out_.derivative = step / params_.dt_s;
  return out_;
}

}  // namespace twip
