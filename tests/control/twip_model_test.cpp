#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "firmware/model/twip_model.hpp"
#include "tests/control/direct_dynamics.hpp"

using twip::InertiaTerms;
using twip::RobotParams;

TEST_CASE("f-hat and g-hat equal a direct solve of eq (1)-(2) over the workspace") {
  const RobotParams pf;
  const auto pd = pf.as<double>();
  const InertiaTerms m = InertiaTerms::from(pf);
  // GIVEN states with lean, rates, damping and slopes up to 0.6 rad of both signs
  const double cases[][5] = {{0.0, 0.0, 0.0, 0.0, 0.0},    {0.2, 0.0, 0.0, 0.0, 0.0},
                             {-0.3, 1.5, 0.0, 4.0, 0.17},  {0.25, -2.0, 0.0, -3.0, -0.35},
                             {0.5, 3.0, 0.0, 9.0, 0.6},    {-0.1, 0.4, 0.0, 2.8, -0.6}};
  for (const auto& c : cases) {
    const Eigen::Vector4d x(c[0], c[1], c[2], c[3]);
    const double alpha = c[4];
    const auto d = twip::twip_affine(m, pf.c_w, float(x(0)), float(x(1)), float(x(3)), float(alpha));
    // WHEN the direct solve is evaluated at tau = 0 and tau = 1 N m
    const auto a0 = twip::test::direct_accel(pd, x, alpha, 0.0);
    const auto a1 = twip::test::direct_accel(pd, x, alpha, 1.0);
    // THEN f is the zero-torque acceleration and g the acceleration per N m, to float precision
    const double tol = 2e-5;
    CHECK(d.f1 == doctest::Approx(a0.ddtheta_b).epsilon(tol).scale(1.0));
    CHECK(d.f2 == doctest::Approx(a0.ddtheta_w).epsilon(tol).scale(1.0));
    CHECK(d.g1 == doctest::Approx(a1.ddtheta_b - a0.ddtheta_b).epsilon(tol));
    CHECK(d.g2 == doctest::Approx(a1.ddtheta_w - a0.ddtheta_w).epsilon(tol));
  }
}

TEST_CASE("the corrected eq (9) sign: forward torque accelerates the wheel forward, the body back") {
  const auto d = twip::twip_affine(InertiaTerms::from(RobotParams{}), 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  CHECK(d.g2 > 0.0f);
  CHECK(d.g1 < 0.0f);
  // and Mbar of eq (5) at upright is m11 m22 - m12^2 = 1.4057 kg^2 m^4
  CHECK(d.mbar == doctest::Approx(1.4057).epsilon(2e-4));
}
