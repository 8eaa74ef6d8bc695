#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/controllers.hpp"
#include "firmware/control/lqr_epe.hpp"

using twip::ControllerInput;
using twip::InertiaTerms;
using twip::RobotParams;
using twip::LqrEpe;

TEST_CASE("at the equilibrium of a slope, lqr-epe asks exactly the slope torque and leans for it") {
  // GIVEN the observer reads the 15 deg slope torque n22 sin(alpha) and the robot stands at
  // the lean eq (10) gives for it, on its reference
  const InertiaTerms m = InertiaTerms::from(RobotParams{});
  const float d = m.n22 * std::sin(15.0f * 3.14159265f / 180.0f);
  LqrEpe lqr_epe{RobotParams{}, LqrEpe::Params{}};
  ControllerInput in;
  in.wheel_disturbance_nm = d;
  in.theta_b_rad = std::asin(d / m.n12);
  const twip::ControllerOutput out = lqr_epe.update(in);
  // THEN the lean reference is that equilibrium (6.74 deg) and the torque is the feed-forward alone
  CHECK(out.theta_b_ref_rad == doctest::Approx(std::asin(d / m.n12)));
  CHECK(out.theta_b_ref_rad * 180.0f / 3.14159265f == doctest::Approx(6.74f).epsilon(0.01));
  CHECK(out.tau_nm == doctest::Approx(d).epsilon(1e-5));
}

TEST_CASE("with no disturbance its first tick is the LQR law with the softer, clipped position term and one tick of lean trim") {
  const LqrEpe::Params p;
  const RobotParams robot;
  // each call on a robot just released: the trim has seen one tick of the 0.05 rad offset
  const auto first_tick = [&](const ControllerInput& in) { return LqrEpe{robot, p}.update(in); };
  ControllerInput in;
  in.theta_b_rad = 0.05f;
  in.dtheta_b_radps = -0.1f;
  in.dtheta_w_radps = 2.0f;
  in.vel_ref_mps = 0.3f;
  in.pos_ref_m = 0.02f;  // 2 cm ahead: inside the clip
  const float r = robot.r;
  const auto& k = p.gain;
  const float trim = 0.05f * p.trim.dt_s / p.trim.tau_s;
  const float expected = k[0] * (0.05f - trim) + k[1] * -0.1f - p.position_gain_scale * k[2] * 0.02f / r +
                         k[3] * (2.0f - 0.3f / r);
  CHECK(first_tick(in).tau_nm == doctest::Approx(expected).epsilon(1e-5));
  CHECK(first_tick(in).theta_b_ref_rad == doctest::Approx(trim));
  // WHEN the robot is 1 m behind THEN the position term is that of the 4.5 cm clip
  ControllerInput far = in;
  far.pos_ref_m = 1.0f;
  ControllerInput clip = in;
  clip.pos_ref_m = p.position_error_limit_m;
  CHECK(first_tick(far).tau_nm == doctest::Approx(first_tick(clip).tau_nm).epsilon(1e-6));
  CHECK(first_tick(far).tau_nm < first_tick(in).tau_nm);  // behind: drive forward (less braking)
}

TEST_CASE("Controllers dispatches kLqrEpe, and its params name the bad field") {
  const RobotParams robot;
  twip::Controllers ctl{robot, twip::Controllers::Params::for_robot(robot)};
  ControllerInput in;
  in.theta_b_rad = 0.1f;
  in.wheel_disturbance_nm = 3.0f;
  CHECK(ctl.update(twip::ControllerKind::kLqrEpe, in).tau_nm ==
        LqrEpe{robot, LqrEpe::Params{}}.update(in).tau_nm);
  LqrEpe::Params p;
  CHECK(p.validate(robot) == nullptr);
  p.position_error_limit_m = 0.0f;
  CHECK(std::string(p.validate(robot)) == "position_error_limit_m");
  p = LqrEpe::Params{};
  p.position_gain_scale = -1.0f;
  CHECK(std::string(p.validate(robot)) == "position_gain_scale");
  RobotParams weightless = robot;
  weightless.m_b = 0.0f;
  CHECK(std::string(LqrEpe::Params{}.validate(weightless)) == "robot");
}

TEST_CASE("GIVEN the pitch estimate reads 31 mrad more than the ground's equilibrium (an accelerometer x offset) WHEN "
          "it balances for 5 s THEN the lean reference has moved onto the offset, so the torque no longer fights it") {
  LqrEpe lqr_epe{RobotParams{}, LqrEpe::Params{}};
  ControllerInput in;
  in.theta_b_rad = 0.3f / 9.8f;
  twip::ControllerOutput out;
  for (int k = 0; k < 5000; ++k) out = lqr_epe.update(in);
  CHECK(out.theta_b_ref_rad == doctest::Approx(in.theta_b_rad).epsilon(0.01));
  CHECK(std::fabs(out.tau_nm) < 0.01f * LqrEpe::Params{}.gain[0] * in.theta_b_rad);
  // AND a release starts from no trim
  lqr_epe.reset();
  CHECK(lqr_epe.trim_rad() == 0.0f);
}
