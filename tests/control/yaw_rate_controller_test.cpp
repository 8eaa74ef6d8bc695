#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/yaw_rate_controller.hpp"

using twip::YawRateController;

namespace {

// The yaw row of the plant, upright: J0 ddpsi = k diff - c_w k^2 dpsi (sim_host/plant/README.md).
struct YawPlant {
  twip::YawTermsT<float> t;
  float c_w;
  float rate = 0.0f;
  void step(float diff_nm, float dt) {
    rate += dt * (t.k_track * diff_nm - c_w * t.k_track * t.k_track * rate) / t.j0;
  }
};

}  // namespace

TEST_CASE("params: the defaults are valid and each bad field is named") {
  YawRateController::Params p;
  twip::RobotParams robot;
  CHECK(p.validate(robot) == nullptr);
  p.kp_per_s = 0.0f;
  CHECK(std::string(p.validate(robot)) == "kp_per_s");
  p = {};
  robot.track_m = -1.0f;
  CHECK(std::string(p.validate(robot)) == "robot");
}

TEST_CASE("the feed-forward inverts the yaw model: a reference ramp is tracked with no error") {
  // GIVEN the model plant and a reference ramping at 4 rad/s^2 to 0.5 rad/s
  YawRateController::Params p;
  const twip::RobotParams robot;
  YawRateController c(robot, p);
  YawPlant plant{twip::YawTermsT<float>::from(robot), robot.c_w};
  float ref = 0.0f, worst = 0.0f;
  for (int i = 0; i < 1000; ++i) {
    const float accel = ref < 0.5f ? 4.0f : 0.0f;
    const twip::YawCommand cmd = c.update({ref, accel, plant.rate, 0.0f, false});
    plant.step(cmd.diff_torque_nm, p.dt_s);
    ref = std::fmin(0.5f, ref + accel * p.dt_s);
    worst = std::fmax(worst, std::fabs(ref - plant.rate));
  }
  // THEN the rate never lags by more than the discretisation (one tick of the ramp)
  CHECK(worst < 4.0f * p.dt_s * 1.5f);
  CHECK(plant.rate == doctest::Approx(0.5f).epsilon(1e-3));
}

TEST_CASE("the PI removes a model error: a plant 50 % heavier in yaw still settles") {
  // GIVEN a plant with 1.5 times the modelled yaw inertia and the reference ramp of above
  YawRateController::Params p;
  const twip::RobotParams robot;
  YawRateController c(robot, p);
  YawPlant plant{twip::YawTermsT<float>::from(robot), robot.c_w};
  plant.t.j0 *= 1.5f;
  float ref = 0.0f, peak = 0.0f;
  for (int i = 0; i < 3000; ++i) {
    const float accel = ref < 0.5f ? 4.0f : 0.0f;
    plant.step(c.update({ref, accel, plant.rate, 0.0f, false}).diff_torque_nm, p.dt_s);
    ref = std::fmin(0.5f, ref + accel * p.dt_s);
    peak = std::fmax(peak, plant.rate);
  }
  // THEN it reaches the reference (integral action) with an overshoot of a few percent
  // (5.5 % by the same recursion in double; a feed-forward alone would settle 1/1.5 short)
  CHECK(plant.rate == doctest::Approx(0.5f).epsilon(1e-3));
  CHECK(peak < 0.5f * 1.07f);
}

TEST_CASE("the integral stops while the allocator clips the difference, and is bounded") {
  YawRateController::Params p;
  const twip::RobotParams robot;
  YawRateController c(robot, p);
  // GIVEN a large persistent error while clipped
  twip::YawCommand clipped{};
  for (int i = 0; i < 1000; ++i) clipped = c.update({1.0f, 0.0f, 0.0f, 0.0f, true});
  // THEN the output is the proportional part alone (no integral grew)
  const twip::YawTermsT<float> t = twip::YawTermsT<float>::from(robot);
  const float p_only = t.j0 / t.k_track * p.kp_per_s * 1.0f + robot.c_w * t.k_track * 1.0f;
  CHECK(clipped.diff_torque_nm == doctest::Approx(p_only).epsilon(1e-5));
  // AND unclipped for 10 s the integral stops at its bound
  twip::YawCommand free{};
  for (int i = 0; i < 10000; ++i) free = c.update({1.0f, 0.0f, 0.0f, 0.0f, false});
  CHECK(free.diff_torque_nm ==
        doctest::Approx(p_only + t.j0 / t.k_track * p.ki_per_s2 * p.max_integral_rad).epsilon(1e-4));
}

TEST_CASE("a pitched body turns heavier: the command scales with J(theta_b)") {
  YawRateController::Params p;
  twip::RobotParams robot;
  robot.c_w = 0.0f;
  YawRateController a(robot, p), b(robot, p);
  const twip::YawTermsT<float> t = twip::YawTermsT<float>::from(robot);
  const float upright = a.update({0.0f, 1.0f, 0.0f, 0.0f, false}).diff_torque_nm;
  const float pitched = b.update({0.0f, 1.0f, 0.0f, 0.5f, false}).diff_torque_nm;
  const float s = std::sin(0.5f);
  CHECK(pitched / upright == doctest::Approx((t.j0 + t.j_pitch * s * s) / t.j0).epsilon(1e-5));
}

TEST_CASE("disabled, or given a non-finite input, it asks for no difference at all") {
  YawRateController::Params p;
  const twip::RobotParams robot;
  p.enabled = false;
  YawRateController off(robot, p);
  CHECK(off.update({0.5f, 4.0f, 0.0f, 0.0f, false}).diff_torque_nm == 0.0f);
  YawRateController on(robot, YawRateController::Params{});
  CHECK(on.update({NAN, 0.0f, 0.0f, 0.0f, false}).diff_torque_nm == 0.0f);
  CHECK(on.update({0.5f, 0.0f, INFINITY, 0.0f, false}).diff_torque_nm == 0.0f);
}
