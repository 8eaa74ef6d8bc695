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
  // WHEN the robot is 1 m behind on level ground THEN the position term is that of the 0.5 m clip
  ControllerInput far = in;
  far.pos_ref_m = 1.0f;
  ControllerInput clip = in;
  clip.pos_ref_m = p.position_error_limit_m;
  CHECK(first_tick(far).tau_nm == doctest::Approx(first_tick(clip).tau_nm).epsilon(1e-6));
  CHECK(first_tick(far).tau_nm < first_tick(in).tau_nm);  // behind: drive forward (less braking)
}

TEST_CASE("GIVEN a steep slope's torque on the wheels WHEN the robot is far off its path THEN the position term "
          "is clipped at 4.5 cm, and between the full and the steep slope the clip narrows linearly in sin(slope)") {
  const LqrEpe::Params p;
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const float r = robot.r;
  // the position term alone: the torque with the robot e_ref behind less the torque on its path
  const auto position_term = [&](float slope_rad, float behind_m) {
    ControllerInput in;
    in.wheel_disturbance_nm = m.n22 * std::sin(slope_rad);
    in.theta_b_rad = std::asin(in.wheel_disturbance_nm / m.n12);
    ControllerInput off = in;
    off.pos_ref_m = behind_m;
    return LqrEpe{robot, p}.update(off).tau_nm - LqrEpe{robot, p}.update(in).tau_nm;
  };
  const float per_m = -p.position_gain_scale * p.gain[2] / r;  // N m per m behind, unclipped
  CHECK(position_term(0.1f, 0.2f) == doctest::Approx(per_m * 0.2f).epsilon(1e-4));   // inside the 0.5 m clip
  CHECK(position_term(0.1f, 2.0f) == doctest::Approx(per_m * 0.5f).epsilon(1e-4));   // level-ish: 0.5 m
  CHECK(position_term(0.55f, 2.0f) == doctest::Approx(per_m * 0.045f).epsilon(1e-3));  // steep: 4.5 cm
  CHECK(position_term(0.55f, -2.0f) == doctest::Approx(-per_m * 0.045f).epsilon(1e-3));  // ahead: the same clip
  // halfway in sin between 0.32 and 0.48 rad: halfway between the clips
  const float mid = std::asin(0.5f * (std::sin(p.position_full_slope_rad) + std::sin(p.position_steep_slope_rad)));
  CHECK(position_term(mid, 2.0f) == doctest::Approx(per_m * 0.5f * (0.5f + 0.045f)).epsilon(1e-3));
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
  p.position_error_steep_m = 0.6f;  // wider than the level-ground clip
  CHECK(std::string(p.validate(robot)) == "position_error_steep_m");
  p = LqrEpe::Params{};
  p.position_steep_slope_rad = p.position_full_slope_rad;
  CHECK(std::string(p.validate(robot)) == "position_steep_slope_rad");
  p = LqrEpe::Params{};
  p.position_full_slope_rad = -0.1f;
  CHECK(std::string(p.validate(robot)) == "position_full_slope_rad");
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

TEST_CASE("GIVEN a robot at the equilibrium of a steepening slope WHEN released THEN its lean reference is the "
          "equilibrium for adapt_after_s, and after that leans ahead of it by lead_s times its rate") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  LqrEpe lqr_epe{robot, p};
  const float rate_radps = 0.05f;  // the equilibrium lean rises at 0.05 rad/s (2.9 deg/s)
  float worst_held = 0.0f;
  twip::ControllerOutput out;
  float theta_eq = 0.0f;
  const int ticks = static_cast<int>(3.0f / p.trim.dt_s);
  for (int k = 1; k <= ticks; ++k) {
    theta_eq = rate_radps * static_cast<float>(k) * p.trim.dt_s;
    ControllerInput in;
    in.wheel_disturbance_nm = m.n12 * std::sin(theta_eq);
    in.theta_b_rad = theta_eq;  // the body sits on it: no trim, no scale to learn
    out = lqr_epe.update(in);
    if (static_cast<float>(k) * p.trim.dt_s < p.adapt_after_s)
      worst_held = std::fmax(worst_held, std::fabs(out.theta_b_ref_rad - theta_eq));
  }
  CHECK(worst_held < 1e-5f);
  CHECK(out.theta_b_ref_rad - theta_eq == doctest::Approx(p.lead.lead_s * rate_radps).epsilon(0.03));
  CHECK(lqr_epe.lean_scale() == doctest::Approx(0.0f).epsilon(1e-4));
  // AND a release holds the lead again
  lqr_epe.reset();
  ControllerInput in;
  in.wheel_disturbance_nm = m.n12 * std::sin(theta_eq);
  in.theta_b_rad = theta_eq;
  CHECK(lqr_epe.update(in).theta_b_ref_rad == doctest::Approx(theta_eq).epsilon(1e-5));
}

namespace {

// A body that balances at 1.25x the model's equilibrium (a shorter one) on a slope rocking at
// 0.1 Hz around a lean of 0.1 rad, at time t s after the release, on its reference speed.
ControllerInput shorter_body_rocking(const InertiaTerms& m, float t) {
  const float theta_eq = 0.1f + 0.08f * std::sin(2.0f * 3.14159265f * 0.1f * t);
  ControllerInput in;
  in.wheel_disturbance_nm = m.n12 * std::sin(theta_eq);
  in.theta_b_rad = 1.25f * theta_eq;
  return in;
}

}  // namespace

TEST_CASE("GIVEN a body that balances at 1.25x the model's equilibrium (a shorter body) on a changing slope WHEN "
          "released THEN the lean scale stays 0 for scale_after_s, then learns towards +0.25") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  REQUIRE(p.scale_after_s < p.adapt_after_s);
  LqrEpe lqr_epe{robot, p};
  float scale_before = 1.0f;
  const int ticks = static_cast<int>(8.0f / p.trim.dt_s);
  for (int k = 1; k <= ticks; ++k) {
    const float t = static_cast<float>(k) * p.trim.dt_s;
    lqr_epe.update(shorter_body_rocking(m, t));
    if (t < p.scale_after_s - 0.5f * p.trim.dt_s) scale_before = std::fmin(scale_before, std::fabs(lqr_epe.lean_scale()));
  }
  MESSAGE("lean scale after 8 s: " << lqr_epe.lean_scale());
  CHECK(scale_before == 0.0f);
  CHECK(lqr_epe.lean_scale() > 0.1f);
  CHECK(lqr_epe.lean_scale() < 0.4f);
}

TEST_CASE("GIVEN a shorter body whose lean scale has been learnt (it leans 1.25x the model's equilibrium on a climb) "
          "WHEN it falls 0.5 m/s behind THEN the trust stays whole; WHEN 0.5 m/s ahead or 0.9 m/s behind THEN it "
          "takes lean away") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  LqrEpe learnt{robot, p};
  const float theta_eq = 0.1f;
  const auto tick = [&](LqrEpe& lqr_epe, float speed_error_mps, float theta_b_rad) {
    ControllerInput in;
    in.wheel_disturbance_nm = m.n12 * std::sin(theta_eq);
    in.theta_b_rad = theta_b_rad;
    in.vel_ref_mps = 0.3f;
    in.dtheta_w_radps = (0.3f + speed_error_mps) / robot.r;
    return lqr_epe.update(in);
  };
  const int ticks = static_cast<int>(8.0f / p.trim.dt_s);
  for (int k = 1; k <= ticks; ++k) {
    ControllerInput in = shorter_body_rocking(m, static_cast<float>(k) * p.trim.dt_s);
    in.vel_ref_mps = 0.3f;
    in.dtheta_w_radps = 0.3f / robot.r;
    learnt.update(in);
  }
  REQUIRE(learnt.lean_scale() > p.trust_lean_scale_min);
  const float theta_b = learnt.lean_scale() * theta_eq + theta_eq;
  LqrEpe behind = learnt;
  tick(behind, -0.5f, theta_b);
  CHECK(behind.trust() == 1.0f);
  LqrEpe ahead = learnt;
  tick(ahead, 0.5f, theta_b);
  CHECK(ahead.trust() == doctest::Approx(1.0f / (1.0f + 0.6f * 0.6f)));  // 0.3 m/s past the band, 0.5 wide
  LqrEpe far_behind = learnt;
  tick(far_behind, -0.9f, theta_b);
  CHECK(far_behind.trust() == doctest::Approx(1.0f / (1.0f + 1.4f * 1.4f)));
  // AND a body whose scale is the model's (a fresh release, scale 0) behind on the climb loses trust as before
  LqrEpe fresh{robot, p};
  tick(fresh, -0.5f, theta_eq);
  CHECK(fresh.trust() == doctest::Approx(1.0f / (1.0f + 0.6f * 0.6f)));
}

TEST_CASE("GIVEN a robot on a steepening slope after the start hold WHEN its wheels' yaw rate parts from the gyro's "
          "by 0.08 rad/s (a bump under one wheel) THEN the lead is halved; within 0.03 rad/s it is whole; a peak keeps "
          "it down for about one_wheel_decay_s") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  LqrEpe plain{robot, p}, one_wheel{robot, p}, quiet{robot, p};
  const auto tick = [&](LqrEpe& lqr_epe, float t, float mismatch) {
    const float theta_eq = 0.05f + 0.02f * t;  // steepening: the lead leans ahead of it
    ControllerInput in;
    in.wheel_disturbance_nm = m.n12 * std::sin(theta_eq);
    in.theta_b_rad = theta_eq;
    in.wheel_yaw_mismatch_radps = mismatch;
    return lqr_epe.update(in).theta_b_ref_rad;
  };
  const int ticks = static_cast<int>(3.0f / p.trim.dt_s);
  float ref_plain = 0.0f, ref_one = 0.0f, ref_quiet = 0.0f;
  for (int k = 1; k <= ticks; ++k) {
    const float t = static_cast<float>(k) * p.trim.dt_s;
    ref_plain = tick(plain, t, 0.0f);
    ref_one = tick(one_wheel, t, t > 2.5f ? 0.08f : 0.0f);
    ref_quiet = tick(quiet, t, t > 2.5f ? -0.025f : 0.0f);
  }
  const float eq = 0.05f + 0.02f * 3.0f;
  REQUIRE(ref_plain - eq > 0.001f);  // the lead acts
  CHECK(ref_quiet == ref_plain);
  CHECK((ref_one - eq) == doctest::Approx(0.5f * (ref_plain - eq)).epsilon(0.02));
  // AND 1 s after the wheels agree again the held peak has decayed into the dead band
  for (int k = ticks + 1; k <= ticks + static_cast<int>(1.0f / p.trim.dt_s); ++k) {
    const float t = static_cast<float>(k) * p.trim.dt_s;
    ref_plain = tick(plain, t, 0.0f);
    ref_one = tick(one_wheel, t, 0.0f);
  }
  CHECK(ref_one == doctest::Approx(ref_plain).epsilon(1e-4));
}

TEST_CASE("LqrEpe::Params::validate names the lead and the start hold") {
  const RobotParams robot;
  LqrEpe::Params p;
  p.lead.dt_s = 0.002f;  // not the trim's tick
  CHECK(std::string(p.validate(robot)) == "lead");
  p = LqrEpe::Params{};
  p.lead.max_lead_rad = 1.0f;
  CHECK(std::string(p.validate(robot)) == "lead");
  p = LqrEpe::Params{};
  p.adapt_after_s = -1.0f;
  CHECK(std::string(p.validate(robot)) == "adapt_after_s");
  p.adapt_after_s = NAN;
  CHECK(std::string(p.validate(robot)) == "adapt_after_s");
  p = LqrEpe::Params{};
  p.scale_after_s = p.adapt_after_s + 0.5f;  // the scale may not wait past the start hold
  CHECK(std::string(p.validate(robot)) == "scale_after_s");
  p.scale_after_s = -0.1f;
  CHECK(std::string(p.validate(robot)) == "scale_after_s");
}

TEST_CASE("GIVEN a robot at a slope's equilibrium lean WHEN it rolls back 0.7 m/s below its reference speed THEN the "
          "law takes the slope's feed-forward and lean at half trust; within 0.2 m/s of it at whole trust") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  const float d = m.n22 * std::sin(15.0f * 3.14159265f / 180.0f);
  const float theta_eq = std::asin(d / m.n12);  // 0.118 rad: inside the start hold's 0.2 rad
  const auto first_tick = [&](float speed_error_mps, LqrEpe& lqr_epe) {
    ControllerInput in;
    in.wheel_disturbance_nm = d;
    in.theta_b_rad = theta_eq;  // on the equilibrium: the trim's first tick learns nothing
    in.vel_ref_mps = 0.3f;
    in.dtheta_w_radps = (0.3f + speed_error_mps) / robot.r;
    return lqr_epe.update(in);
  };
  const float k4_term = p.gain[3] * -0.7f / robot.r;
  LqrEpe rolling{robot, p};
  const twip::ControllerOutput out = first_tick(-0.7f, rolling);
  CHECK(rolling.trust() == doctest::Approx(0.5f));  // 0.5 m/s past the 0.2 m/s dead band, 0.5 m/s width
  CHECK(out.theta_b_ref_rad == doctest::Approx(0.5f * theta_eq).epsilon(1e-5));
  CHECK(out.tau_nm == doctest::Approx(0.5f * d + p.gain[0] * 0.5f * theta_eq + k4_term).epsilon(1e-5));
  // AND with the robot 0.15 m/s slow the law is the whole one: the feed-forward and the velocity term
  LqrEpe slow{robot, p};
  const twip::ControllerOutput near = first_tick(-0.15f, slow);
  CHECK(slow.trust() == 1.0f);
  CHECK(near.theta_b_ref_rad == doctest::Approx(theta_eq).epsilon(1e-5));
  CHECK(near.tau_nm == doctest::Approx(d + p.gain[3] * -0.15f / robot.r).epsilon(1e-5));
  // AND a release trusts again
  rolling.reset();
  CHECK(rolling.trust() == 1.0f);
}

TEST_CASE("GIVEN a robot released beside a 30 deg slope WHEN the observer reads its torque THEN the lean reference "
          "is held to hold_lean_max_rad for adapt_after_s, and is the slope's whole equilibrium after it") {
  const RobotParams robot;
  const InertiaTerms m = InertiaTerms::from(robot);
  const LqrEpe::Params p;
  const float d = m.n22 * 0.5f;
  const float theta_eq = std::asin(d / m.n12);  // 0.229 rad
  REQUIRE(theta_eq > p.hold_lean_max_rad);
  LqrEpe lqr_epe{robot, p};
  ControllerInput in;
  in.wheel_disturbance_nm = d;
  in.theta_b_rad = p.hold_lean_max_rad;  // the body on the held lean: nothing for the trim to learn
  in.vel_ref_mps = 0.0f;
  float worst_held = 0.0f;
  const int hold_ticks = static_cast<int>(p.adapt_after_s / p.trim.dt_s);
  for (int k = 0; k < hold_ticks; ++k)
    worst_held = std::fmax(worst_held, std::fabs(lqr_epe.update(in).theta_b_ref_rad - p.hold_lean_max_rad));
  CHECK(worst_held < 1e-5f);
  // WHEN the hold ends and the body takes the whole lean for 2 s (the lead's step response has died out)
  in.theta_b_rad = theta_eq;
  twip::ControllerOutput out;
  for (int k = 0; k < 2 * hold_ticks; ++k) out = lqr_epe.update(in);
  CHECK(out.theta_b_ref_rad == doctest::Approx(theta_eq).epsilon(2e-3));
}

TEST_CASE("LqrEpe::Params::validate names the hold's lean clamp and the trust's band") {
  const RobotParams robot;
  LqrEpe::Params p;
  p.hold_lean_max_rad = 0.0f;
  CHECK(std::string(p.validate(robot)) == "hold_lean_max_rad");
  p = LqrEpe::Params{};
  p.trust_speed_error_mps = -0.1f;
  CHECK(std::string(p.validate(robot)) == "trust_speed_error_mps");
  p.trust_speed_error_mps = NAN;
  CHECK(std::string(p.validate(robot)) == "trust_speed_error_mps");
  p = LqrEpe::Params{};
  p.trust_width_mps = 0.0f;
  CHECK(std::string(p.validate(robot)) == "trust_width_mps");
  p.trust_width_mps = INFINITY;
  CHECK(std::string(p.validate(robot)) == "trust_width_mps");
  p = LqrEpe::Params{};
  p.trust_lean_scale_min = NAN;
  CHECK(std::string(p.validate(robot)) == "trust_lean_scale_min");
  p = LqrEpe::Params{};
  p.one_wheel_deadband_radps = -0.01f;
  CHECK(std::string(p.validate(robot)) == "one_wheel_deadband_radps");
  p = LqrEpe::Params{};
  p.one_wheel_width_radps = 0.0f;
  CHECK(std::string(p.validate(robot)) == "one_wheel_width_radps");
  p = LqrEpe::Params{};
  p.one_wheel_decay_s = 0.0f;
  CHECK(std::string(p.validate(robot)) == "one_wheel_decay_s");
  p = LqrEpe::Params{};
  p.trust_signed_max_mps = -0.1f;
  CHECK(std::string(p.validate(robot)) == "trust_signed_max_mps");
  p.trust_signed_max_mps = INFINITY;
  CHECK(std::string(p.validate(robot)) == "trust_signed_max_mps");
}
