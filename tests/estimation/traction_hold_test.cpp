#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "firmware/estimation/traction_hold.hpp"

using twip::TractionHold;

TEST_CASE("GIVEN wheels rolling at 3 rad/s WHEN one lifts off (yaw rates 2 rad/s apart) and the mean reads 20 rad/s "
          "for 0.1 s THEN the controllers see 3 rad/s and an angle advanced by it, and after the slip the angle keeps the offset") {
  TractionHold::Params p;
  p.dt_s = 0.001f;
  TractionHold hold{p};
  hold.reset();
  float theta = 0.0f;
  // rolling: passed through
  for (int i = 0; i < 100; ++i) {
    theta += 3.0f * p.dt_s;
    const TractionHold::Wheel w = hold.update(theta, 3.0f, false, 0.0f);
    CHECK(w.dtheta_w_radps == 3.0f);
    CHECK(w.theta_w_rad == theta);
  }
  // slipping: the mean wheel spins at 20 rad/s, the held rate stays
  TractionHold::Wheel w{};
  for (int i = 0; i < 100; ++i) {
    theta += 20.0f * p.dt_s;
    w = hold.update(theta, 20.0f, true, i % 10 == 0 ? 2.0f : 0.05f);  // the rates swing back through agreement
    CHECK(w.dtheta_w_radps == 3.0f);
  }
  // 0.1 s + 0.1 s at 3 rad/s, not 0.3 + 2.0 rad
  CHECK(w.theta_w_rad == doctest::Approx(0.6f).epsilon(1e-4));
  CHECK(hold.offset_rad() == doctest::Approx(1.7f).epsilon(1e-4));
  // back on the ground at 2 rad/s: the rate passes, the angle keeps the 1.7 rad offset
  theta += 2.0f * p.dt_s;
  w = hold.update(theta, 2.0f, false, 0.0f);
  CHECK(w.dtheta_w_radps == 2.0f);
  CHECK(w.theta_w_rad == doctest::Approx(theta - 1.7f).epsilon(1e-4));
  // a release starts afresh
  hold.reset();
  CHECK(hold.update(theta, 2.0f, false, 0.0f).theta_w_rad == theta);
}

TEST_CASE("GIVEN a slip the detector reports with the yaw rates within engage_radps (a turn at a tilt) THEN the rate "
          "is passed on; the hold starts only past it") {
  TractionHold hold{TractionHold::Params{}};
  CHECK(hold.update(0.0f, 3.0f, false, 0.0f).dtheta_w_radps == 3.0f);
  CHECK(hold.update(0.0f, 3.5f, true, 0.17f).dtheta_w_radps == 3.5f);  // lqr's 21 deg turn on MuJoCo's sine
  CHECK_FALSE(hold.holding());
  CHECK(hold.update(0.0f, 4.0f, true, 0.6f).dtheta_w_radps == 3.5f);   // a wheel off the ground
  CHECK(hold.holding());
  CHECK(hold.update(0.0f, 9.0f, true, 0.0f).dtheta_w_radps == 3.5f);   // still reported: still held
  CHECK(hold.update(0.0f, 3.0f, false, 0.0f).dtheta_w_radps == 3.0f);  // the report ends: the hold too
  CHECK_FALSE(hold.holding());
}

TEST_CASE("GIVEN a slip reported before any rolling tick THEN the rate is passed on, and a non-finite rate leaves the hold "
          "as it was") {
  TractionHold hold{TractionHold::Params{}};
  CHECK(hold.update(1.0f, 5.0f, true, 1.0f).dtheta_w_radps == 5.0f);  // nothing to hold yet: it becomes the held rate
  CHECK(hold.update(1.0f, 9.0f, true, 1.0f).dtheta_w_radps == 5.0f);
  const float offset = hold.offset_rad();
  const TractionHold::Wheel w = hold.update(1.0f, std::numeric_limits<float>::quiet_NaN(), true, 1.0f);
  CHECK(std::isnan(w.dtheta_w_radps));
  CHECK(hold.offset_rad() == offset);
  CHECK(hold.update(1.0f, 9.0f, true, 1.0f).dtheta_w_radps == 5.0f);
  TractionHold::Params bad;
  bad.dt_s = 0.0f;
  CHECK(std::string(bad.validate()) == "dt_s");
  bad = TractionHold::Params{};
  bad.engage_radps = -1.0f;
  CHECK(std::string(bad.validate()) == "engage_radps");
  CHECK(TractionHold::Params{}.validate() == nullptr);
}
