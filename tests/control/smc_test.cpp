#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "firmware/control/smc.hpp"
#include "firmware/control/smc_epe.hpp"
#include "tests/control/direct_dynamics.hpp"

using twip::ControllerInput;
using twip::ControllerStatus;
using twip::Smc;
using twip::SmcEpe;

namespace {

const twip::RobotParams kRobot{};
constexpr float kR = 0.107f;

ControllerInput state(float th_b, float dth_b, float th_w, float dth_w) {
  ControllerInput in;
  in.theta_b_rad = th_b;
  in.dtheta_b_radps = dth_b;
  in.theta_w_rad = th_w;
  in.dtheta_w_radps = dth_w;
  return in;
}

// ds/dt of eq (17) under the direct model of eq (1)-(2) with the given torque.
double surface_rate(const ControllerInput& in, double tau, double th_b_ref_rate, double alpha) {
  const Eigen::Vector4d x(in.theta_b_rad, in.dtheta_b_radps, in.theta_w_rad, in.dtheta_w_radps);
  const auto a = twip::test::direct_accel(kRobot.as<double>(), x, alpha, tau);
  return 15.0 * (x(1) - th_b_ref_rate) + 6.0 * a.ddtheta_b + 0.5 * (x(3) - in.vel_ref_mps / kR) +
         a.ddtheta_w - in.acc_ref_mps2 / kR;
}

}  // namespace

TEST_CASE("s is c . (x - x_ref) of eq (17) with c = [15, 6, 0.5, 1]") {
  // GIVEN theta_b 0.1, rate -0.2, theta_w 1.0 vs ref 0.8 rad, wheel rate 0.5 vs ref 0.3 rad/s
  ControllerInput in = state(0.1f, -0.2f, 1.0f, 0.5f);
  in.pos_ref_m = 0.8f * kR;
  in.vel_ref_mps = 0.3f * kR;
  const auto out = Smc{kRobot, Smc::Params{}}.update(in);
  // THEN s = 1.5 - 1.2 + 0.1 + 0.2 = 0.6
  CHECK(out.surface == doctest::Approx(0.6).epsilon(1e-5));
  CHECK(out.theta_b_ref_rad == 0.0f);
}

TEST_CASE("the torque makes s_dot = -rho sat(s/phi) under the true model (eq 18 + reference terms)") {
  const Smc smc{kRobot, Smc::Params{}};
  const float rho = 10.0f;
  const float phi = 0.5f;
  // GIVEN states inside and outside the boundary layer, with moving and accelerating references
  const ControllerInput cases[] = {state(0.01f, 0.0f, 0.0f, 0.0f), state(0.2f, 0.0f, 0.0f, 0.0f),
                                   state(-0.15f, 0.8f, 3.0f, -2.0f), state(0.05f, -0.3f, 10.0f, 2.5f)};
  for (ControllerInput in : cases) {
    in.pos_ref_m = 1.0f;
    in.vel_ref_mps = 0.3f;
    in.acc_ref_mps2 = 0.5f;
    const auto out = smc.update(in);
    REQUIRE(out.status == ControllerStatus::kOk);
    const double sat = std::fmax(-1.0, std::fmin(1.0, out.surface / phi));
    // THEN applying tau to eq (1)-(2) (flat ground: Smc's model is exact there) gives the
    // commanded reaching law; tolerance is float rounding of the ~100 rad/s^2 terms
    CHECK(surface_rate(in, out.tau_nm, 0.0, 0.0) == doctest::Approx(-rho * sat).epsilon(1e-4).scale(10.0));
  }
}

TEST_CASE("a robot exactly on a constant-velocity reference has s = 0 and only cancels damping") {
  ControllerInput in = state(0.0f, 0.0f, 25.0f, 0.3f / kR);
  in.pos_ref_m = 25.0f * kR;
  in.vel_ref_mps = 0.3f;
  const auto out = Smc{kRobot, Smc::Params{}}.update(in);
  CHECK(out.surface == doctest::Approx(0.0).scale(1.0).epsilon(1e-5));
  // the torque holds the speed against the wheel damping c_w dtheta_w = 0.1 * 2.804 N m
  CHECK(out.tau_nm == doctest::Approx(0.1 * 0.3 / 0.107).epsilon(1e-3));
}

TEST_CASE("the boundary layer keeps the torque continuous across s = 0 (no chatter)") {
  const Smc smc{kRobot, Smc::Params{}};
  // GIVEN two states with s = -/+6e-5 rad/s either side of 0
  const auto lo = smc.update(state(-1e-5f / 15.0f, 0.0f, 0.0f, -5e-5f));
  const auto hi = smc.update(state(1e-5f / 15.0f, 0.0f, 0.0f, 5e-5f));
  REQUIRE(lo.surface < 0.0f);
  REQUIRE(hi.surface > 0.0f);
  // THEN tau moves by about rho / (phi |c g|) * ds = 22.8 N m s * 1.2e-4 rad/s, not the
  // 2 rho / |c g| = 22.8 N m jump sgn(s) would make
  CHECK(std::fabs(hi.tau_nm - lo.tau_nm) < 0.01f);
  // and outside the layer the switching term is saturated at rho
  const auto far = smc.update(state(0.0f, 0.0f, 0.0f, 0.6f));
  const auto farther = smc.update(state(0.0f, 0.0f, 0.0f, 0.7f));
  CHECK(std::fabs(farther.tau_nm - far.tau_nm) < 0.2f);
}

TEST_CASE("on a 10 deg slope at equilibrium SmcEpe holds with the static torque, Smc does not") {
  // GIVEN the slope alpha = 10 deg and the equilibrium pitch of eq (10)/(27)
  const float alpha = 10.0f * 3.14159265f / 180.0f;
  const auto m = twip::InertiaTerms::from(kRobot);
  const float th_eq = std::asin(m.n22 * std::sin(alpha) / m.n12);
  ControllerInput in = state(th_eq, 0.0f, 4.0f, 0.0f);
  in.pos_ref_m = 4.0f * kR;
  in.theta_b_eq_rad = th_eq;
  in.alpha_hat_rad = alpha;
  // WHEN SmcEpe and Smc see the robot standing still at that equilibrium
  const auto epe = SmcEpe{kRobot, SmcEpe::Params{}}.update(in);
  const auto smc = Smc{kRobot, Smc::Params{}}.update(in);
  // THEN SmcEpe's surface is 0 and its torque is the holding torque n22 sin(alpha) = 5.993 N m
  const double hold = 34.5126 * std::sin(10.0 * M_PI / 180.0);
  CHECK(epe.surface == doctest::Approx(0.0).scale(1.0));
  CHECK(epe.tau_nm == doctest::Approx(hold).epsilon(1e-4));
  CHECK(epe.theta_b_ref_rad == th_eq);
  // and that torque leaves the true system at rest
  const auto acc = twip::test::direct_accel(kRobot.as<double>(),
                                            Eigen::Vector4d(th_eq, 0, 4, 0), alpha, epe.tau_nm);
  CHECK(acc.ddtheta_b == doctest::Approx(0.0).scale(1.0).epsilon(1e-4));
  CHECK(acc.ddtheta_w == doctest::Approx(0.0).scale(1.0).epsilon(1e-4));
  // while plain Smc (theta_b_ref = 0, model at alpha = 0) asks for a very different torque
  CHECK(std::fabs(smc.tau_nm - hold) > 5.0);
}

TEST_CASE("SmcEpe's reference-rate term is the -c1 dtheta_b_ref of s_dot") {
  const SmcEpe epe{kRobot, SmcEpe::Params{}};
  ControllerInput in = state(0.05f, 0.1f, 0.0f, 0.0f);
  in.theta_b_eq_rad = 0.04f;
  in.theta_b_eq_rate_radps = 0.2f;
  const auto out = epe.update(in);
  const double sat = std::fmax(-1.0, std::fmin(1.0, out.surface / 0.5));
  CHECK(surface_rate(in, out.tau_nm, 0.2, 0.0) == doctest::Approx(-5.0 * sat).epsilon(1e-4).scale(10.0));
}

TEST_CASE("near the c g-hat singularity (|theta_b + alpha| ~ 45 deg) the division is guarded") {
  // GIVEN SmcEpe told the slope is 0.75 rad with the body leaning 0.1 rad: c g-hat ~ +0.1
  ControllerInput in = state(0.1f, 0.0f, 0.0f, 0.0f);
  in.alpha_hat_rad = 0.75f;
  in.theta_b_eq_rad = 0.1f;
  const auto out = SmcEpe{kRobot, SmcEpe::Params{}}.update(in);
  // THEN the floor is used, the status says so and the torque stays finite and bounded
  CHECK(out.status == ControllerStatus::kModelGuarded);
  CHECK(std::isfinite(out.tau_nm));
  CHECK(std::fabs(out.tau_nm) < 500.0f);
  // and in the normal workspace the guard is inactive
  in.alpha_hat_rad = 0.17f;
  CHECK(SmcEpe{kRobot, SmcEpe::Params{}}.update(in).status == ControllerStatus::kOk);
}

namespace {

// paper-sine's steepest descent and the lean it needs: |theta_b + alpha| = 48.1 deg, past
// the 45.3 deg where c2 = 6 makes c g-hat change sign.
constexpr double kDescent = -33.6 * M_PI / 180.0;

ControllerInput on_descent(double th_b, float dth_b, float dth_w) {
  ControllerInput in = state(static_cast<float>(th_b), dth_b, 4.0f, dth_w);
  in.pos_ref_m = 4.0f * kR;
  in.alpha_hat_rad = static_cast<float>(kDescent);
  return in;
}

double equilibrium_lean(double alpha) {
  const auto m = twip::InertiaTerms::from(kRobot);
  return std::asin(m.n22 * std::sin(alpha) / m.n12);  // eq (10)/(27): -14.5 deg
}

}  // namespace

TEST_CASE("past the fixed surface's c g-hat singularity the law still steers s (c2 raised)") {
  const SmcEpe epe{kRobot, SmcEpe::Params{}};
  const double th_eq = equilibrium_lean(kDescent);
  const double rho = 5.0;
  const double phi = 0.5;
  // GIVEN SmcEpe on the 33.6 deg descent at tilt 48 deg, moving, inside and outside the layer
  const ControllerInput cases[] = {on_descent(th_eq + 0.01, 0.05f, -0.3f), on_descent(th_eq - 0.02, -0.4f, 1.5f),
                                   on_descent(th_eq + 0.05, 0.2f, -1.0f)};
  for (ControllerInput in : cases) {
    in.theta_b_eq_rad = static_cast<float>(th_eq);
    // WHEN the law runs and its torque drives eq (1)-(2) for +-h
    const auto out = epe.update(in);
    const Eigen::Vector4d x(in.theta_b_rad, in.dtheta_b_radps, in.theta_w_rad, in.dtheta_w_radps);
    const Eigen::Vector4d xdot = twip::test::direct_xdot(kRobot.as<double>(), x, kDescent, out.tau_nm);
    const double h = 1e-3;
    auto surface_at = [&](const Eigen::Vector4d& y) {
      ControllerInput moved = in;
      moved.theta_b_rad = static_cast<float>(y(0));
      moved.dtheta_b_radps = static_cast<float>(y(1));
      moved.theta_w_rad = static_cast<float>(y(2));
      moved.dtheta_w_radps = static_cast<float>(y(3));
      return static_cast<double>(epe.update(moved).surface);
    };
    const double s_dot = (surface_at(x + h * xdot) - surface_at(x - h * xdot)) / (2.0 * h);
    // THEN the surface the law reports moves at the commanded -rho sat(s/phi) (with c2 = 6 and
    // c g-hat floored it moved the wrong way), and the status says the surface was changed
    const double sat = std::fmax(-1.0, std::fmin(1.0, out.surface / phi));
    CHECK(s_dot == doctest::Approx(-rho * sat).scale(1.0).epsilon(1e-3));
    CHECK(out.status == ControllerStatus::kModelGuarded);
  }
}

TEST_CASE("at the equilibrium lean of a 33.6 deg descent SmcEpe holds the robot and is stable there") {
  const SmcEpe epe{kRobot, SmcEpe::Params{}};
  const double th_eq = equilibrium_lean(kDescent);
  auto closed_loop = [&](const Eigen::Vector4d& dx) {
    ControllerInput in = on_descent(th_eq + dx(0), static_cast<float>(dx(1)), static_cast<float>(dx(3)));
    in.theta_w_rad = static_cast<float>(4.0 + dx(2));
    in.theta_b_eq_rad = static_cast<float>(th_eq);
    const Eigen::Vector4d x(th_eq + dx(0), dx(1), 4.0 + dx(2), dx(3));
    return twip::test::direct_xdot(kRobot.as<double>(), x, kDescent, epe.update(in).tau_nm);
  };
  // GIVEN the robot at rest at its equilibrium lean, tilt 48.1 deg from the ground normal
  // WHEN SmcEpe runs there THEN its torque leaves the true system at rest (c2 = 6 with c g-hat
  // floored left 92 rad/s^2)
  const Eigen::Vector4d rest = closed_loop(Eigen::Vector4d::Zero());
  CHECK(rest(1) == doctest::Approx(0.0).scale(1.0).epsilon(1e-3));
  CHECK(rest(3) == doctest::Approx(0.0).scale(1.0).epsilon(1e-3));
  // AND the closed loop linearised there is stable: -27.9, -10 (rho / phi), -7.7, -0.54 1/s
  const Eigen::Vector4cd eig = twip::test::jacobian_at_rest(closed_loop, 1e-4).eigenvalues();
  for (int i = 0; i < 4; ++i) CHECK(eig(i).real() < -0.4);
}

TEST_CASE("bad Smc parameters are named by validate()") {
  CHECK(Smc::Params{}.validate(kRobot) == nullptr);
  CHECK(SmcEpe::Params{}.validate(kRobot) == nullptr);
  CHECK(SmcEpe::Params{}.smc.rho == 5.0f);
  Smc::Params p;
  p.rho = 0.0f;
  CHECK(std::string(p.validate(kRobot)) == "rho");
  p = {};
  p.phi = NAN;
  CHECK(std::string(p.validate(kRobot)) == "phi");
  p = {};
  p.c3 = -1.0f;
  CHECK(std::string(p.validate(kRobot)) == "c3");
  p = {};
  p.c2 = 4.996f;  // (m11 + m12) / (m22 + m12): c g-hat = 0 at upright
  CHECK(std::string(p.validate(kRobot)) == "c2");
  p = {};
  p.min_cg_fraction = 0.0f;
  CHECK(std::string(p.validate(kRobot)) == "min_cg_fraction");
  twip::RobotParams inside_out = kRobot;
  inside_out.r = -0.1f;
  CHECK(std::string(Smc::Params{}.validate(inside_out)) == "r");
}
