#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <string>

#include "firmware/control/controllers.hpp"
#include "firmware/control/state_feedback_check.hpp"
#include "firmware/control/lqr.hpp"
#include "tests/control/direct_dynamics.hpp"

using twip::ControllerInput;
using twip::ControllerKind;
using twip::ControllerStatus;
using twip::Controllers;
using twip::Lqr;

TEST_CASE("LQR torque is +K (x - x_ref) with the generated gains (eq 29, tau = -u)") {
  const Lqr lqr{twip::RobotParams{}, Lqr::Params{}};
  ControllerInput in;
  in.theta_b_rad = 0.1f;
  in.dtheta_b_radps = -0.2f;
  in.theta_w_rad = 1.0f;
  in.dtheta_w_radps = 0.5f;
  in.pos_ref_m = 0.8f * 0.107f;
  in.vel_ref_mps = 0.3f * 0.107f;
  const auto& k = twip::lqr_gains::kGain;
  const float expected = k[0] * 0.1f - k[1] * 0.2f + k[2] * 0.2f + k[3] * 0.2f;
  CHECK(lqr.update(in).tau_nm == doctest::Approx(expected).epsilon(1e-5));
  // a forward lean is caught by driving the wheel forward
  ControllerInput lean;
  lean.theta_b_rad = 0.2f;
  CHECK(lqr.update(lean).tau_nm == doctest::Approx(0.2 * 156.03).epsilon(1e-3));
}

TEST_CASE("Controllers dispatches on ControllerKind and refuses unknown kinds with zero torque") {
  const twip::RobotParams robot;
  Controllers ctl{robot, Controllers::Params{}};
  ControllerInput in;
  in.theta_b_rad = 0.2f;
  in.alpha_hat_rad = 0.1f;
  in.theta_b_eq_rad = 0.05f;
  const auto lqr = ctl.update(ControllerKind::kLqr, in);
  const auto smc = ctl.update(ControllerKind::kSmc, in);
  const auto epe = ctl.update(ControllerKind::kSmcEpe, in);
  CHECK(lqr.tau_nm == Lqr{robot, Lqr::Params{}}.update(in).tau_nm);
  CHECK(smc.tau_nm == twip::Smc{robot, twip::Smc::Params{}}.update(in).tau_nm);
  CHECK(epe.tau_nm == twip::SmcEpe{robot, twip::SmcEpe::Params{}}.update(in).tau_nm);
  CHECK(epe.theta_b_ref_rad == 0.05f);
  CHECK(lqr.tau_nm != smc.tau_nm);
  CHECK(smc.tau_nm != epe.tau_nm);
  const auto bad = ctl.update(static_cast<ControllerKind>(200), in);
  CHECK(bad.tau_nm == 0.0f);
  CHECK(bad.status == ControllerStatus::kUnknownKind);
}

TEST_CASE("Controllers built on a robot run every controller on that robot, and validate names bad fields") {
  // GIVEN a robot on 12 cm wheels (the paper's: 10.7 cm) and its controllers
  twip::RobotParams robot;
  robot.r = 0.12f;
  const twip::RobotParams paper;
  const auto p = Controllers::Params::for_robot(robot);
  CHECK(p.validate(robot) == nullptr);
  // WHEN each kind is asked for the torque on a path error and a slope torque
  ControllerInput in;
  in.theta_b_rad = 0.05f;
  in.pos_ref_m = 0.1f;
  in.wheel_disturbance_nm = 2.0f;
  const auto on = [&](ControllerKind kind, const twip::RobotParams& r, const Controllers::Params& cp) {
    Controllers ctl{r, cp};
    return ctl.update(kind, in).tau_nm;
  };
  // THEN each is its own class built on the loop's robot, and not the paper robot's torque
  CHECK(on(ControllerKind::kLqr, robot, p) == Lqr{robot, p.lqr}.update(in).tau_nm);
  CHECK(on(ControllerKind::kSmc, robot, p) == twip::Smc{robot, p.smc}.update(in).tau_nm);
  CHECK(on(ControllerKind::kSmcEpe, robot, p) == twip::SmcEpe{robot, p.smc_epe}.update(in).tau_nm);
  twip::LqrEpe lqr_epe{robot, p.lqr_epe};
  CHECK(on(ControllerKind::kLqrEpe, robot, p) == lqr_epe.update(in).tau_nm);
  for (ControllerKind kind : {ControllerKind::kLqr, ControllerKind::kSmc, ControllerKind::kSmcEpe, ControllerKind::kLqrEpe})
    CHECK(on(kind, robot, p) != on(kind, paper, p));
  Lqr::Params lp;
  lp.gain[1] = INFINITY;
  CHECK(std::string(lp.validate(paper)) == "gain");
  lp = {};
  twip::RobotParams flat = paper;
  flat.r = 0.0f;
  CHECK(std::string(lp.validate(flat)) == "r");
  auto cp = Controllers::Params{};
  cp.smc_epe.smc.phi = -1.0f;
  CHECK(std::string(cp.validate(paper)) == "smc_epe");
  CHECK(std::string(cp.smc_epe.validate(paper)) == "phi");
}

TEST_CASE("a gain set that does not stabilise the robot it runs on is refused as 'gain'") {
  // GIVEN the paper's LQR gains: they stabilise the paper's robot
  const twip::RobotParams robot;
  Lqr::Params lp;
  CHECK(lp.validate(robot) == nullptr);
  CHECK(twip::check_state_feedback(robot, lp.gain).stable);
  // WHEN the pitch gain drops to 60 N m/rad (closed-loop poles +0.80 +- 4.0i)
  lp.gain[0] = 60.0f;
  // THEN validate names the gain, and so does lqr-epe's (the same feedback)
  CHECK(std::string(lp.validate(robot)) == "gain");
  twip::LqrEpe::Params lqr_epe;
  lqr_epe.gain = lp.gain;
  CHECK(std::string(lqr_epe.validate(robot)) == "gain");
  // AND set_balance_gain gives lqr and lqr-epe the one design
  auto cp = Controllers::Params::for_robot(twip::RobotParams{});
  cp.set_balance_gain({160.0f, 42.0f, 6.0f, 5.0f});
  CHECK(cp.lqr.gain[0] == 160.0f);
  CHECK(cp.lqr_epe.gain[3] == 5.0f);
  cp.set_balance_gain(lp.gain);
  CHECK(std::string(cp.validate(robot)) == "lqr");
}

TEST_CASE("the closed-loop polynomial of the check has the poles the CARE tool printed") {
  // GIVEN the paper's robot with the design's damping (c_w = 0, lqr_gains.hpp)
  twip::RobotParams robot;
  robot.c_w = 0.0f;
  const auto k = twip::check_state_feedback(robot, twip::lqr_gains::kGain);
  // THEN its polynomial is (p^2 + 7.3552 p + 19.613) (p^2 + 7.6284 p + 15.115), from the
  // header's eigenvalues -3.6776 +- 2.4674i, -3.8142 +- 0.7529i
  CHECK(k.stable);
  CHECK(k.poly[3] == doctest::Approx(7.3552 + 7.6284).epsilon(1e-4));
  CHECK(k.poly[0] == doctest::Approx((3.6776 * 3.6776 + 2.4674 * 2.4674) * (3.8142 * 3.8142 + 0.7529 * 0.7529))
                         .epsilon(1e-3));
}

TEST_CASE("the check's polynomial is the closed loop of the direct model, damping and all") {
  // GIVEN a 20 % heavier body with c_w = 0.3 and a gain that is not the LQR's
  twip::RobotParams robot;
  robot.m_b *= 1.2f;
  robot.c_w = 0.3f;
  const std::array<float, 4> gain = {170.0f, 35.0f, 4.0f, 6.0f};
  // WHEN the closed loop tau = K x is linearised by finite differences of the direct model
  const auto p = robot.as<double>();
  const Eigen::Matrix4d a = twip::test::jacobian_at_rest([&](const Eigen::Vector4d& x) {
    const double tau = gain[0] * x(0) + gain[1] * x(1) + gain[2] * x(2) + gain[3] * x(3);
    return twip::test::direct_xdot(p, x, 0.0, tau);
  });
  // THEN its characteristic polynomial, prod (p - lambda_i), has the check's coefficients
  const Eigen::Vector4cd eig = a.eigenvalues();
  Eigen::Vector<std::complex<double>, 5> poly = Eigen::Vector<std::complex<double>, 5>::Zero();
  poly(0) = 1.0;  // poly(i): coefficient of p^(4-i)
  for (int i = 0; i < 4; ++i)
    for (int k = i + 1; k >= 1; --k) poly(k) -= eig(i) * poly(k - 1);
  const auto k = twip::check_state_feedback(robot, gain);
  for (int i = 0; i < 4; ++i) CHECK(k.poly[size_t(i)] == doctest::Approx(poly(4 - i).real()).epsilon(1e-5));
  // AND the verdict is the eigenvalues'
  bool all_left = true;
  for (int i = 0; i < 4; ++i) all_left = all_left && eig(i).real() < 0.0;
  CHECK(k.stable == all_left);
}
