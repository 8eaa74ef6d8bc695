#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/controllers.hpp"
#include "firmware/control/lqr.hpp"

using twip::ControllerInput;
using twip::ControllerKind;
using twip::ControllerStatus;
using twip::Controllers;
using twip::Lqr;

TEST_CASE("LQR torque is +K (x - x_ref) with the generated gains (eq 29, tau = -u)") {
  const Lqr lqr{Lqr::Params{}};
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
  Controllers ctl{Controllers::Params{}};
  ControllerInput in;
  in.theta_b_rad = 0.2f;
  in.alpha_hat_rad = 0.1f;
  in.theta_b_eq_rad = 0.05f;
  const auto lqr = ctl.update(ControllerKind::kLqr, in);
  const auto smc = ctl.update(ControllerKind::kSmc, in);
  const auto epe = ctl.update(ControllerKind::kSmcEpe, in);
  CHECK(lqr.tau_nm == Lqr{Lqr::Params{}}.update(in).tau_nm);
  CHECK(smc.tau_nm == twip::Smc{twip::Smc::Params{}}.update(in).tau_nm);
  CHECK(epe.tau_nm == twip::SmcEpe{twip::SmcEpe::Params{}}.update(in).tau_nm);
  CHECK(epe.theta_b_ref_rad == 0.05f);
  CHECK(lqr.tau_nm != smc.tau_nm);
  CHECK(smc.tau_nm != epe.tau_nm);
  const auto bad = ctl.update(static_cast<ControllerKind>(200), in);
  CHECK(bad.tau_nm == 0.0f);
  CHECK(bad.status == ControllerStatus::kUnknownKind);
}

TEST_CASE("for_robot gives every controller the same robot, and validate names bad fields") {
  twip::RobotParams robot;
  robot.r = 0.12f;
  const auto p = Controllers::Params::for_robot(robot);
  CHECK(p.lqr.wheel_radius_m == 0.12f);
  CHECK(p.smc.robot.r == 0.12f);
  CHECK(p.smc_epe.smc.robot.r == 0.12f);
  CHECK(p.validate() == nullptr);
  Lqr::Params lp;
  lp.gain[1] = INFINITY;
  CHECK(std::string(lp.validate()) == "gain");
  lp = {};
  lp.wheel_radius_m = 0.0f;
  CHECK(std::string(lp.validate()) == "wheel_radius_m");
  auto cp = Controllers::Params{};
  cp.smc_epe.smc.phi = -1.0f;
  CHECK(std::string(cp.validate()) == "phi");
}
