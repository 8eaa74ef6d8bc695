#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lean_trim.hpp"

using twip::LeanTrim;

TEST_CASE("GIVEN a pitch estimate 31 mrad off the equilibrium (0.3 m/s^2 accelerometer x offset) WHEN balancing "
          "THEN the trim learns it with the 1 s time constant") {
  LeanTrim::Params p;
  p.dt_s = 0.001f;
  LeanTrim trim(p);
  const float offset = 0.3f / 9.8f;
  float t = 0.0f;
  for (int k = 0; k < 1000; ++k) t = trim.update(offset, false);
  CHECK(t == doctest::Approx(offset * (1.0f - std::exp(-1.0f))).epsilon(0.01));
  for (int k = 0; k < 4000; ++k) t = trim.update(offset, false);
  CHECK(t == doctest::Approx(offset).epsilon(0.01));
}

TEST_CASE("GIVEN a learnt trim WHEN the torque saturates or the input is not finite THEN it holds; reset clears it") {
  LeanTrim::Params p;
  p.dt_s = 0.001f;
  LeanTrim trim(p);
  for (int k = 0; k < 3000; ++k) trim.update(0.02f, false);
  const float held = trim.trim_rad();
  CHECK(trim.update(-0.5f, true) == held);
  CHECK(trim.update(NAN, false) == held);
  CHECK(trim.update(INFINITY, false) == held);
  trim.reset();
  CHECK(trim.trim_rad() == 0.0f);
}

TEST_CASE("GIVEN an offset beyond max_trim_rad (a fall, not a sensor offset) THEN the trim never exceeds the limit") {
  LeanTrim::Params p;
  p.dt_s = 0.001f;
  LeanTrim trim(p);
  for (int k = 0; k < 20000; ++k) trim.update(0.8f, false);
  CHECK(trim.trim_rad() <= p.max_trim_rad);
  CHECK(trim.trim_rad() == doctest::Approx(p.max_trim_rad).epsilon(0.001));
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
}
