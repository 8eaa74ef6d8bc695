#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lean_trim.hpp"

using twip::LeanTrim;

namespace {

LeanTrim::Params at_1khz() {
  LeanTrim::Params p;
  p.dt_s = 0.001f;
  p.fit.dt_s = p.dt_s;
  return p;
}

}  // namespace

TEST_CASE("GIVEN a pitch estimate 31 mrad off the equilibrium (0.3 m/s^2 accelerometer x offset) WHEN balancing "
          "THEN the trim learns it with the 1 s time constant") {
  const LeanTrim::Params p = at_1khz();
  LeanTrim trim(p);
  const float offset = 0.3f / 9.8f;
  float t = 0.0f;
  for (int k = 0; k < 1000; ++k) t = trim.update(offset, 0.0f, 0.0f, 0.0f, false, false);
  CHECK(t == doctest::Approx(offset * (1.0f - std::exp(-1.0f))).epsilon(0.01));
  for (int k = 0; k < 4000; ++k) t = trim.update(offset, 0.0f, 0.0f, 0.0f, false, false);
  CHECK(t == doctest::Approx(offset).epsilon(0.01));
}

TEST_CASE("GIVEN a learnt trim WHEN the torque saturates or the input is not finite THEN it holds; reset clears it") {
  const LeanTrim::Params p = at_1khz();
  LeanTrim trim(p);
  for (int k = 0; k < 3000; ++k) trim.update(0.02f, 0.0f, 0.0f, 0.0f, false, false);
  const float held = trim.trim_rad();
  CHECK(trim.update(-0.5f, 0.0f, 0.0f, 0.0f, true, true) == held);
  CHECK(trim.update(NAN, 0.0f, 0.0f, 0.0f, false, true) == held);
  CHECK(trim.update(0.0f, INFINITY, 0.0f, 0.0f, false, true) == held);
  CHECK(trim.update(0.0f, 0.1f, NAN, 0.0f, false, true) == held);
  CHECK(trim.update(0.0f, 0.1f, 0.0f, -INFINITY, false, true) == held);
  CHECK(trim.scale() == 0.0f);
  trim.reset();
  CHECK(trim.trim_rad() == 0.0f);
}

namespace {

// GIVEN a body whose n12 is `n12_ratio` of the model's, standing on each tick at its true
// equilibrium for a slope that rocks the model's lean between -0.2 and 0.2 rad (a 12 s wave),
// read by a pitch estimate `offset_rad` off the vertical, for `seconds`.
LeanTrim rocked(float n12_ratio, float offset_rad, float seconds, bool learn_scale) {
  const LeanTrim::Params p = at_1khz();
  LeanTrim trim(p);
  const int n = static_cast<int>(seconds / p.dt_s);
  for (int k = 0; k < n; ++k) {
    const float theta_eq = 0.2f * std::sin(0.5236f * static_cast<float>(k) * p.dt_s);
    const float theta_b = std::asin(std::sin(theta_eq) / n12_ratio) + offset_rad;
    trim.update(theta_b, theta_eq, 0.0f, 0.0f, false, learn_scale);
  }
  return trim;
}

}  // namespace

TEST_CASE("GIVEN a body 20 % lighter than the model (n12 x0.8) and a 20 mrad IMU offset on a rocking slope WHEN it "
          "balances for 60 s THEN the scale learns the 1/0.8 lean and the offset the IMU's, apart") {
  const LeanTrim trim = rocked(0.8f, 0.02f, 60.0f, true);
  // asin(sin(x) / 0.8) / x is 1.25 at small leans and 1.27 at 0.2 rad
  CHECK(trim.scale() == doctest::Approx(0.26f).epsilon(0.05));
  CHECK(trim.trim_rad() == doctest::Approx(0.02f).epsilon(0.15));
  // AND a 40 % heavier one gets a negative scale
  CHECK(rocked(1.4f, 0.0f, 60.0f, true).scale() == doctest::Approx(1.0f / 1.4f - 1.0f).epsilon(0.1));
}

TEST_CASE("GIVEN learn_scale is false (lqr-epe's start hold) THEN the scale stays 0 and the offset alone follows") {
  const LeanTrim trim = rocked(0.8f, 0.0f, 20.0f, false);
  CHECK(trim.scale() == 0.0f);
}

TEST_CASE("GIVEN a body 40 % lighter than the model (it wants a scale of 0.7) THEN the scale reaches max_scale and "
          "never passes it") {
  const LeanTrim::Params p = at_1khz();
  LeanTrim trim(p);
  float highest = 0.0f;
  for (int k = 0; k < 60000; ++k) {
    const float theta_eq = 0.2f * std::sin(0.5236f * static_cast<float>(k) * p.dt_s);
    trim.update(std::asin(std::sin(theta_eq) / 0.6f), theta_eq, 0.0f, 0.0f, false, true);
    highest = std::fmax(highest, trim.scale());
  }
  CHECK(highest == p.fit.max_scale);
}

TEST_CASE("LeanTrim::Params::validate names the bad field") {
  LeanTrim::Params p;
  CHECK(p.validate() == nullptr);
  p.tau_s = 0.0f;
  CHECK(std::string(p.validate()) == "tau_s");
  p = LeanTrim::Params{};
  p.max_trim_rad = 0.5f;
  CHECK(std::string(p.validate()) == "max_trim_rad");
  p = LeanTrim::Params{};
  p.dt_s = NAN;
  CHECK(std::string(p.validate()) == "dt_s");
  p = LeanTrim::Params{};
  p.fit.dt_s = 0.002f;  // not the trim's tick
  CHECK(std::string(p.validate()) == "fit");
  p = LeanTrim::Params{};
  p.fit.max_scale = NAN;
  CHECK(std::string(p.validate()) == "fit");
}
