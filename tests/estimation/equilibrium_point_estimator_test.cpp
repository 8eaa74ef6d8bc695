#include "firmware/estimation/equilibrium_point_estimator.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

using twip::EquilibriumPointEstimator;

namespace {
constexpr double kDeg = 3.14159265358979 / 180.0;
}

TEST_CASE("eq (27) gives the lean that balances the slope torque (eq 10)") {
  // GIVEN the paper's robot
  const EquilibriumPointEstimator epe(twip::RobotParams{});
  const twip::RobotParamsT<double> p{};
  const auto t = twip::InertiaTermsT<double>::from(p);
  for (const double slope_deg : {0.0, 5.0, 10.0, 20.0, 35.0}) {
    // WHEN the slope estimate is slope_deg
    const auto up = epe.update(static_cast<float>(slope_deg * kDeg));
    const auto down = epe.update(static_cast<float>(-slope_deg * kDeg));
    // THEN n12 sin th* = n22 sin a (eq 10) to float precision, symmetric in the slope's sign
    CHECK(up.valid);
    CHECK_FALSE(up.clamped);
    CHECK(t.n12 * std::sin(up.theta_b_rad) ==
          doctest::Approx(t.n22 * std::sin(slope_deg * kDeg)).epsilon(1e-5).scale(1e-5));
    CHECK(down.theta_b_rad == -up.theta_b_rad);
  }
  // and the values quoted in the header: 10 deg -> 4.52 deg, 35 deg -> 15.1 deg
  CHECK(epe.update(static_cast<float>(10 * kDeg)).theta_b_rad / kDeg ==
        doctest::Approx(4.52).epsilon(2e-3));
  CHECK(epe.update(static_cast<float>(35 * kDeg)).theta_b_rad / kDeg ==
        doctest::Approx(15.07).epsilon(2e-3));
}

TEST_CASE("with no static equilibrium the asin argument is clamped and flagged") {
  // GIVEN a light body on heavy wheels: (m_w + m_b) r / (m_b l_c) = (20 + 1) 0.1 / (1 * 0.3) = 7
  twip::RobotParams robot;
  robot.m_w = 20.0f;
  robot.m_b = 1.0f;
  robot.r = 0.1f;
  robot.l_c = 0.3f;
  const EquilibriumPointEstimator epe(robot);
  // WHEN the slope is 10 deg (7 sin 10 deg = 1.22 > 1)
  const auto e = epe.update(static_cast<float>(10 * kDeg));
  const auto n = epe.update(static_cast<float>(-10 * kDeg));
  // THEN the lean saturates at +-90 deg and is flagged
  CHECK(e.clamped);
  CHECK(e.theta_b_rad == doctest::Approx(3.14159265 / 2));
  CHECK(n.theta_b_rad == doctest::Approx(-3.14159265 / 2));
  // AND a NaN slope gives an invalid, zero result
  const auto bad = epe.update(NAN);
  CHECK_FALSE(bad.valid);
  CHECK(bad.theta_b_rad == 0.0f);
}
