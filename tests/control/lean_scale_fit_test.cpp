#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lean_scale_fit.hpp"

using twip::LeanScaleFit;

namespace {

LeanScaleFit::Params params() {
  LeanScaleFit::Params p;
  p.dt_s = 0.001f;
  return p;
}

// A slope that rocks the model's equilibrium lean between -0.2 and 0.2 rad (a 12 s wave).
float rocking_lean(int tick) { return 0.2f * std::sin(0.5236f * static_cast<float>(tick) * 0.001f); }

// GIVEN a body whose n12 is `n12_ratio` of the model's, at its true equilibrium on each tick,
// read by a pitch estimate `offset_rad` off the vertical, swinging at `pitch_rate_radps`, for
// `seconds` of the rocking slope.
LeanScaleFit fitted(float n12_ratio, float offset_rad, float seconds, float pitch_rate_radps = 0.0f) {
  LeanScaleFit fit(params());
  const int n = static_cast<int>(seconds / 0.001f);
  for (int k = 0; k < n; ++k) {
    const float theta_eq = rocking_lean(k);
    fit.update(std::asin(std::sin(theta_eq) / n12_ratio) + offset_rad, theta_eq, pitch_rate_radps, 0.0f, true);
  }
  return fit;
}

}  // namespace

TEST_CASE("GIVEN a body 20 % lighter than the model and a 20 mrad IMU offset WHEN the slope has rocked once (12 s) "
          "THEN the fit has the body's scale and the IMU's offset apart") {
  const LeanScaleFit fit = fitted(0.8f, 0.02f, 12.0f);
  // asin(sin(x) / 0.8) / x is 1.25 at small leans and 1.27 at 0.2 rad
  CHECK(fit.scale() == doctest::Approx(0.26f).epsilon(0.04));
  CHECK(fit.offset_rad() == doctest::Approx(0.02f).epsilon(0.1));
  // AND a 40 % heavier body gets its negative scale
  CHECK(fitted(1.4f, 0.0f, 12.0f).scale() == doctest::Approx(1.0f / 1.4f - 1.0f).epsilon(0.05));
}

TEST_CASE("GIVEN an offset and no scale error WHEN the slope rocks THEN the offset is not taken for a scale") {
  const LeanScaleFit fit = fitted(1.0f, 0.03f, 12.0f);
  CHECK(std::fabs(fit.scale()) < 0.01f);
  CHECK(fit.offset_rad() == doctest::Approx(0.03f).epsilon(0.05));
}

TEST_CASE("GIVEN the same body swinging at 0.9 rad/s THEN a tick teaches the fit a tenth as much") {
  // 4 s of the rocking slope (0 to 0.2 rad and half way back): the static fit has half of the
  // 0.26 scale, the swinging one much less
  const float still = fitted(0.8f, 0.0f, 4.0f).scale();
  const float swinging = fitted(0.8f, 0.0f, 4.0f, 0.9f).scale();
  CHECK(still > 0.12f);
  CHECK(swinging < 0.5f * still);
  CHECK(swinging > 0.0f);
}

TEST_CASE("GIVEN learn_scale is false (lqr-epe's start hold) THEN the scale stays 0 and the offset alone learns") {
  LeanScaleFit fit(params());
  for (int k = 0; k < 5000; ++k) {
    const float theta_eq = rocking_lean(k);
    fit.update(1.25f * theta_eq + 0.01f, theta_eq, 0.0f, 0.0f, false);
  }
  CHECK(fit.scale() == 0.0f);
  CHECK(fit.offset_rad() != 0.0f);
}

TEST_CASE("GIVEN a body 40 % lighter than the model (it wants a scale of 0.7) THEN the scale stops at max_scale") {
  const LeanScaleFit fit = fitted(0.6f, 0.0f, 24.0f);
  CHECK(fit.scale() == params().max_scale);
}

TEST_CASE("GIVEN a fitted scale WHEN an input is not finite THEN the fit holds; reset returns it to the prior") {
  LeanScaleFit fit = fitted(0.8f, 0.0f, 6.0f);
  const float held = fit.scale();
  const float offset = fit.offset_rad();
  fit.update(NAN, 0.1f, 0.0f, 0.0f, true);
  fit.update(0.1f, INFINITY, 0.0f, 0.0f, true);
  fit.update(0.1f, 0.1f, NAN, 0.0f, true);
  fit.update(0.1f, 0.1f, 0.0f, -INFINITY, true);
  CHECK(fit.scale() == held);
  CHECK(fit.offset_rad() == offset);
  fit.reset();
  CHECK(fit.scale() == 0.0f);
  CHECK(fit.offset_rad() == 0.0f);
}

TEST_CASE("LeanScaleFit::Params::validate names the bad field") {
  CHECK(params().validate() == nullptr);
  LeanScaleFit::Params p = params();
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
  p = params();
  p.noise_rad2s = NAN;
  CHECK(std::string(p.validate()) == "noise_rad2s");
  p = params();
  p.memory_s = 0.0005f;  // below one tick
  CHECK(std::string(p.validate()) == "memory_s");
  p = params();
  p.offset_sd_rad = 1.0f;
  CHECK(std::string(p.validate()) == "offset_sd_rad");
  p = params();
  p.scale_sd = -0.1f;
  CHECK(std::string(p.validate()) == "scale_sd");
  p = params();
  p.static_pitch_rate_radps = 0.0f;
  CHECK(std::string(p.validate()) == "static_pitch_rate_radps");
  p = params();
  p.static_speed_error_mps = INFINITY;
  CHECK(std::string(p.validate()) == "static_speed_error_mps");
  p = params();
  p.min_scale = -1.0f;  // a zero lean for any slope
  CHECK(std::string(p.validate()) == "min_scale");
  p = params();
  p.max_scale = NAN;
  CHECK(std::string(p.validate()) == "max_scale");
}
