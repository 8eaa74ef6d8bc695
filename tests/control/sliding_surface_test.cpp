#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "firmware/control/sliding_surface.hpp"
#include "firmware/control/smc.hpp"
#include "firmware/control/smc_epe.hpp"
#include "tests/control/direct_dynamics.hpp"

using twip::RobotParams;
using twip::SurfaceGains;

namespace {

constexpr double kDeg = 57.29577951308232;

// The motion left on s = 0, from finite differences of the direct model (independent of
// sliding_surface.cpp): the eigenvalues of (I - B c / (c B)) A other than the one at 0
// (that one is s itself), sorted by real part.
Eigen::Vector3cd zero_dynamics_poles(const RobotParams& robot, const SurfaceGains& c) {
  const auto p = robot.as<double>();
  const double h = 1e-6;
  const Eigen::Matrix4d a =
      twip::test::jacobian_at_rest([&](const Eigen::Vector4d& x) { return twip::test::direct_xdot(p, x, 0.0, 0.0); }, h);
  const Eigen::Vector4d b =
      (twip::test::direct_xdot(p, Eigen::Vector4d::Zero(), 0.0, h) - twip::test::direct_xdot(p, Eigen::Vector4d::Zero(), 0.0, -h)) /
      (2 * h);
  const Eigen::RowVector4d cr(c.c1, c.c2, c.c3, 1.0);
  const Eigen::Matrix4d aeq = (Eigen::Matrix4d::Identity() - b * cr / (cr * b)) * a;
  Eigen::Vector4cd eig = aeq.eigenvalues();
  std::sort(eig.data(), eig.data() + 4, [](auto x, auto y) { return std::abs(x) < std::abs(y); });
  Eigen::Vector3cd out = eig.tail<3>();
  std::sort(out.data(), out.data() + 3, [](auto x, auto y) { return x.real() > y.real(); });
  return out;
}

RobotParams scaled(float RobotParams::*field, float factor) {
  RobotParams r;
  r.*field *= factor;
  return r;
}

}  // namespace

TEST_CASE("the paper's surface on the paper's robot: c2* = 4.996, c g-hat = -0.876, singular at 45.3 deg") {
  // GIVEN the paper's robot and c = [15, 6, 0.5]
  const RobotParams robot;
  const SurfaceGains c;
  // WHEN it is checked
  const twip::SurfaceCheck k = twip::check_surface(robot, c);
  // THEN the numbers Smc's header quotes
  CHECK(k.c2_singular == doctest::Approx(4.996).epsilon(1e-3));
  CHECK(k.cg_upright == doctest::Approx(-0.8759).epsilon(1e-3));
  CHECK(k.singular_tilt_rad * kDeg == doctest::Approx(45.3).epsilon(2e-3));
  CHECK(twip::surface_fault(k, c, 0.5236f) == nullptr);
  // AND the zero dynamics polynomial has the roots of the direct model on s = 0
  const Eigen::Vector3cd z = zero_dynamics_poles(robot, c);
  CHECK(z(0).real() == doctest::Approx(-0.5605).epsilon(1e-3));
  CHECK(z(1).real() == doctest::Approx(-5.946).epsilon(1e-3));
  CHECK(std::abs(z(1).imag()) == doctest::Approx(4.447).epsilon(1e-3));
  const std::complex<double> p = z(1);
  const std::complex<double> value = p * p * p + k.zero.d2 * p * p + k.zero.d1 * p + k.zero.d0;
  CHECK(std::abs(value) < 1e-3 * k.zero.d1);
}

TEST_CASE("a 40 % lighter body makes c2 = 6 unstable: c2* = 6.30 and a zero-dynamics pole at +43 1/s") {
  // GIVEN the robot of issue 12's fall at 0.4 s (m_b x0.6, plant and firmware)
  const RobotParams light = scaled(&RobotParams::m_b, 0.6f);
  const SurfaceGains paper;
  // WHEN the paper's surface is checked on it
  const twip::SurfaceCheck k = twip::check_surface(light, paper);
  // THEN c2 = 6 is below the robot's c2* and c g-hat has the wrong sign at upright
  CHECK(k.c2_singular == doctest::Approx(6.304).epsilon(1e-3));
  CHECK(k.cg_upright > 0.0f);
  CHECK(std::string(twip::surface_fault(k, paper, 0.5236f)) == "c2");
  // AND the direct model agrees: one pole on s = 0 is in the right half plane
  const Eigen::Vector3cd z = zero_dynamics_poles(light, paper);
  CHECK(z(0).real() == doctest::Approx(43.45).epsilon(1e-2));
  // AND Smc refuses it by name (smc and smc-epe share the surface)
  CHECK(std::string(twip::Smc::Params{}.validate(light)) == "c2");
}

TEST_CASE("I_b x1.4 leaves c2 = 6 just above c2* = 5.976: singular at 6.9 deg, a pole at -489 1/s") {
  const RobotParams heavy_top = scaled(&RobotParams::I_b, 1.4f);
  const SurfaceGains paper;
  const twip::SurfaceCheck k = twip::check_surface(heavy_top, paper);
  CHECK(k.c2_singular == doctest::Approx(5.976).epsilon(1e-3));
  CHECK(k.cg_upright == doctest::Approx(-0.0159).epsilon(1e-2));
  CHECK(k.singular_tilt_rad * kDeg == doctest::Approx(6.9).epsilon(2e-2));
  CHECK(zero_dynamics_poles(heavy_top, paper)(2).real() == doctest::Approx(-488.6).epsilon(1e-2));
  // THEN the tilt margin names c2 (stable, but the law is singular a few degrees off upright)
  CHECK(std::string(twip::surface_fault(k, paper, 0.5236f)) == "c2");
}

TEST_CASE("for_robot gives each robot of the study the paper's zero dynamics, and the paper's robot the paper's c") {
  // GIVEN the paper's robot
  const SurfaceGains paper = twip::surface_for_robot(RobotParams{});
  // THEN the design returns the paper's c
  CHECK(paper.c1 == doctest::Approx(15.0).epsilon(1e-6));
  CHECK(paper.c2 == doctest::Approx(6.0).epsilon(1e-6));
  CHECK(paper.c3 == doctest::Approx(0.5).epsilon(1e-6));
  // GIVEN each robot of the robustness table (m_b, I_b, l_c scaled)
  const RobotParams robots[] = {scaled(&RobotParams::m_b, 0.6f), scaled(&RobotParams::m_b, 0.8f),
                                scaled(&RobotParams::m_b, 1.2f), scaled(&RobotParams::m_b, 1.4f),
                                scaled(&RobotParams::I_b, 0.6f), scaled(&RobotParams::I_b, 1.4f),
                                scaled(&RobotParams::l_c, 0.8f), scaled(&RobotParams::l_c, 1.2f)};
  for (const RobotParams& robot : robots) {
    // WHEN Smc and SmcEpe are configured for it
    const twip::Smc::Params smc = twip::Smc::Params::for_robot(robot);
    const twip::SmcEpe::Params epe = twip::SmcEpe::Params::for_robot(robot);
    // THEN both validate, keep their rho, and the motion on s = 0 is the paper's
    CHECK(smc.validate(robot) == nullptr);
    CHECK(epe.validate(robot) == nullptr);
    CHECK(smc.rho == 10.0f);
    CHECK(epe.smc.rho == 5.0f);
    CHECK(epe.smc.c2 == smc.c2);
    CHECK(smc.c2 > twip::check_surface(robot, smc.surface()).c2_singular);
    const Eigen::Vector3cd z = zero_dynamics_poles(robot, smc.surface());
    CHECK(z(0).real() == doctest::Approx(-0.5605).epsilon(1e-3));
    CHECK(z(1).real() == doctest::Approx(-5.946).epsilon(1e-3));
    CHECK(std::abs(z(1).imag()) == doctest::Approx(4.447).epsilon(1e-3));
    CHECK(twip::check_surface(robot, smc.surface()).singular_tilt_rad * kDeg > 40.0);
  }
  // AND the lighter body's surface is the c2 = 7.26 its c2* = 6.30 needs
  CHECK(twip::Smc::Params::for_robot(robots[0]).c2 == doctest::Approx(7.259).epsilon(1e-3));
}

TEST_CASE("a c1 too small for the robot is named: the zero dynamics need c1 > c3 (g2 - k) / (-g1)") {
  // GIVEN the paper's robot and surface, c1_min from the check
  const RobotParams robot;
  SurfaceGains c;
  const float c1_min = twip::check_surface(robot, c).c1_min;
  CHECK(c1_min > 0.0f);
  CHECK(c1_min < c.c1);
  // WHEN c1 is just below it
  c.c1 = 0.99f * c1_min;
  // THEN the fault names c1 and the direct model shows a pole on or right of the axis
  CHECK(std::string(twip::surface_fault(twip::check_surface(robot, c), c, 0.5236f)) == "c1");
  CHECK(zero_dynamics_poles(robot, c)(0).real() > 0.0);
  // AND just above it the motion is stable
  c.c1 = 1.01f * c1_min;
  CHECK(twip::surface_fault(twip::check_surface(robot, c), c, 0.5236f) == nullptr);
  CHECK(zero_dynamics_poles(robot, c)(0).real() < 0.0);
}
