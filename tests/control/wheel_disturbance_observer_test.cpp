#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "firmware/control/wheel_disturbance_observer.hpp"
#include "firmware/model/twip_model.hpp"

using twip::InertiaTerms;
using twip::RobotParams;
using twip::WheelDisturbanceObserver;

namespace {

// The robot standing still on a slope alpha, leaning at its equilibrium and holding itself
// with the wheel torque of eq (2): tau = n22 sin(alpha).
WheelDisturbanceObserver::Input standing(float tau_nm) {
  WheelDisturbanceObserver::Input in;
  in.theta_b_rad = 0.1f;
  in.tau_applied_nm = tau_nm;
  return in;
}

}  // namespace

TEST_CASE("standing still on a slope, the observer converges to the holding torque with time constant 1/K") {
  // GIVEN a 10 deg slope: n22 sin(alpha) = 5.99 N m holds the robot still (eq 2 at rest)
  const InertiaTerms m = InertiaTerms::from(RobotParams{});
  const float alpha = 10.0f * 3.14159265f / 180.0f;
  const float hold = m.n22 * std::sin(alpha);
  WheelDisturbanceObserver dob{RobotParams{}, WheelDisturbanceObserver::Params{}};
  dob.reset(standing(hold));
  // WHEN one time constant (1/K = 55.6 ms = 56 ticks) passes
  twip::WheelDisturbance d{};
  for (int k = 0; k < 56; ++k) d = dob.update(standing(hold));
  // THEN d_hat has risen by 1 - e^-1 of the step (first-order lag, forward Euler at K dt = 0.018)
  CHECK(d.torque_nm == doctest::Approx(hold * (1.0f - std::exp(-1.0f))).epsilon(0.02));
  // AND after ten time constants it is the holding torque and the slope it means
  for (int k = 0; k < 500; ++k) d = dob.update(standing(hold));
  CHECK(d.torque_nm == doctest::Approx(hold).epsilon(1e-3));
  CHECK(d.alpha_rad == doctest::Approx(alpha).epsilon(1e-3));
}

TEST_CASE("rolling at constant speed on level ground against wheel damping, the observer reads no disturbance") {
  // GIVEN 0.3 m/s upright, the motor torque just cancelling the damping c_w phi_dot
  const RobotParams robot{};
  WheelDisturbanceObserver dob{robot, WheelDisturbanceObserver::Params{}};
  WheelDisturbanceObserver::Input in;
  in.dtheta_w_radps = 0.3f / robot.r;
  in.tau_applied_nm = robot.c_w * in.dtheta_w_radps;
  dob.reset(in);
  twip::WheelDisturbance d{};
  for (int k = 0; k < 1000; ++k) d = dob.update(in);
  // THEN d_hat stays at zero (momentum constant, torque balanced)
  CHECK(std::fabs(d.torque_nm) < 1e-4f);
}

TEST_CASE("an impossible disturbance is clamped to the terrain bound as a slope, and bad input is held") {
  WheelDisturbanceObserver::Params p;
  WheelDisturbanceObserver dob{RobotParams{}, p};
  dob.reset(standing(0.0f));
  twip::WheelDisturbance d{};
  // WHEN the torque says 100 N m (beyond n22 = 34.5 N m: no slope explains it)
  for (int k = 0; k < 1000; ++k) d = dob.update(standing(100.0f));
  // THEN the torque estimate follows but the slope is clamped to alpha_max
  CHECK(d.torque_nm > 90.0f);
  CHECK(d.alpha_rad == doctest::Approx(p.alpha_max_rad).epsilon(1e-5));
  // WHEN an input is NaN THEN the estimate is held, not corrupted
  WheelDisturbanceObserver::Input bad = standing(100.0f);
  bad.dtheta_w_radps = std::numeric_limits<float>::quiet_NaN();
  const twip::WheelDisturbance held = dob.update(bad);
  CHECK(held.torque_nm == d.torque_nm);
  bad = standing(std::numeric_limits<float>::infinity());
  CHECK(dob.update(bad).torque_nm == d.torque_nm);
}

TEST_CASE("observer params name the bad field") {
  WheelDisturbanceObserver::Params p;
  const RobotParams robot;
  CHECK(p.validate(robot) == nullptr);
  p.gain_per_s = 600.0f;  // K dt = 0.6: beyond the monotone Euler range
  CHECK(std::string(p.validate(robot)) == "gain_per_s");
  p = WheelDisturbanceObserver::Params{};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate(robot)) == "dt_s");
  p = WheelDisturbanceObserver::Params{};
  p.alpha_max_rad = -1.0f;
  CHECK(std::string(p.validate(robot)) == "alpha_max_rad");
  RobotParams no_wheels = robot;
  no_wheels.m_w = 0.0f;
  CHECK(std::string(WheelDisturbanceObserver::Params{}.validate(no_wheels)) == "robot");
}

TEST_CASE("GIVEN the observer at a slope's torque WHEN a lifted wheel spins down under braking THEN d_hat is held while slipping and resumes from it") {
  // GIVEN standing on a 10 deg slope, d_hat converged to the holding torque
  const RobotParams robot{};
  const float hold = InertiaTerms::from(robot).n22 * std::sin(10.0f * 3.14159265f / 180.0f);
  WheelDisturbanceObserver slipping{robot, WheelDisturbanceObserver::Params{}};
  slipping.reset(standing(hold));
  for (int k = 0; k < 1000; ++k) slipping.update(standing(hold));
  WheelDisturbanceObserver blind = slipping;
  // WHEN the wheels' mean rate falls at 300 rad/s^2 for 20 ms under -5 N m (an unloaded wheel
  // on its own inertia; the loaded robot would decelerate at 13 rad/s^2)
  WheelDisturbanceObserver::Input in = standing(-5.0f);
  twip::WheelDisturbance held{};
  twip::WheelDisturbance read{};
  for (int k = 1; k <= 20; ++k) {
    in.dtheta_w_radps = -0.3f * static_cast<float>(k);
    in.wheels_slipping = true;
    held = slipping.update(in);
    in.wheels_slipping = false;
    read = blind.update(in);
  }
  // THEN the observer told of the slip holds the slope's torque
  CHECK(held.torque_nm == doctest::Approx(hold).epsilon(1e-4));
  // AND the one not told reads the spin-down as a ground torque of more than 3x the slope's
  CHECK(read.torque_nm > 3.0f * hold);
  // WHEN the wheel rolls again at its new rate, the torque holding the slope
  in.tau_applied_nm = hold + robot.c_w * (in.dtheta_w_radps - in.dtheta_b_radps);
  in.wheels_slipping = false;
  // THEN d_hat resumes from the held value, without a step
  CHECK(slipping.update(in).torque_nm == doctest::Approx(hold).epsilon(1e-3));
}
