#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/estimation/heading_estimator.hpp"

using twip::HeadingEstimator;

namespace {

const twip::RobotParams kRobot{};

// The inputs of a robot pitched theta_b turning at `rate` about the vertical: body gyro
// (x, z) from the rotation of the vertical into body axes, wheels from r dphi / track.
HeadingEstimator::Input turning(float rate, float theta_b, float gyro_bias_z = 0.0f) {
  HeadingEstimator::Input in;
  in.gyro_radps = {-rate * std::sin(theta_b), 0.0f, rate * std::cos(theta_b) + gyro_bias_z};
  in.theta_b_rad = theta_b;
  const float spin = 0.5f * rate * kRobot.track_m / kRobot.r;  // each wheel, rad/s
  in.wheel_dphi_radps = {2.0f - spin, 2.0f + spin};               // driving forward, turning
  in.imu_valid = true;
  in.wheels_valid = true;
  return in;
}

// `ticks` updates of a robot whose gyro reads a turn at `gyro_rate` while its wheels read
// `wheel_rate` (a slip: one wheel spinning or skidding); the last estimate.
twip::HeadingEstimate slip(HeadingEstimator& h, float gyro_rate, float wheel_rate, int ticks) {
  twip::HeadingEstimate e;
  for (int i = 0; i < ticks; ++i) {
    HeadingEstimator::Input in = turning(gyro_rate, 0.0f);
    in.wheel_dphi_radps = turning(wheel_rate, 0.0f).wheel_dphi_radps;
    e = h.update(in);
  }
  return e;
}

}  // namespace

TEST_CASE("params: the defaults are valid and each bad field is named") {
  HeadingEstimator::Params p;
  CHECK(p.validate(kRobot) == nullptr);
  twip::RobotParams no_track = kRobot;
  no_track.track_m = 0.0f;
  CHECK(std::string(p.validate(no_track)) == "robot");
  p = {};
  p.bias_tau_s = NAN;
  CHECK(std::string(p.validate(kRobot)) == "bias_tau_s");
  p = {};
  p.max_innovation_radps = 0.0f;
  CHECK(std::string(p.validate(kRobot)) == "max_innovation_radps");
}

TEST_CASE("a pitched robot's yaw rate is the vertical component of the body rate") {
  // GIVEN a robot leaning 0.3 rad turning at 0.5 rad/s, gyro and wheels agreeing
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  twip::HeadingEstimate e;
  // WHEN 1 s passes
  for (int i = 0; i < 1000; ++i) e = h.update(turning(0.5f, 0.3f));
  // THEN the rate is 0.5 rad/s (not the body-z reading 0.5 cos 0.3 = 0.478), the wheels say
  // the same, and the heading is the trapezoid integral from a rate of 0 before the first
  // sample: 0.5 rad less half a tick, 0.49975 rad
  CHECK(e.yaw_rate_radps == doctest::Approx(0.5f).epsilon(1e-5));
  CHECK(e.wheel_yaw_rate_radps == doctest::Approx(0.5f).epsilon(1e-5));
  CHECK(e.heading_rad == doctest::Approx(0.49975f).epsilon(2e-5));
  CHECK(e.gyro_bias_radps == doctest::Approx(0.0f).epsilon(1e-5));
}

TEST_CASE("the wheels' difference calibrates a gyro bias with the bias time constant") {
  // GIVEN a gyro reading 0.02 rad/s too high on z, the robot not turning
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  twip::HeadingEstimate e;
  // WHEN one time constant passes, then five
  for (int i = 0; i < 2000; ++i) e = h.update(turning(0.0f, 0.0f, 0.02f));
  // THEN the learnt bias is 1 - 1/e of it, then all of it, and the rate error goes with it
  CHECK(e.gyro_bias_radps == doctest::Approx(0.02f * (1.0f - std::exp(-1.0f))).epsilon(0.01));
  for (int i = 0; i < 8000; ++i) e = h.update(turning(0.0f, 0.0f, 0.02f));
  CHECK(e.gyro_bias_radps == doctest::Approx(0.02f).epsilon(0.01));
  CHECK(std::fabs(e.yaw_rate_radps) < 2e-4f);
}

TEST_CASE("a momentary wheel slip moves the gyro's rate only through the slow bias filter") {
  // GIVEN a steady turn at 0.5 rad/s, then 20 ms in which the wheels read 2 rad/s of yaw
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  for (int i = 0; i < 1000; ++i) h.update(turning(0.5f, 0.0f));
  const twip::HeadingEstimate e = slip(h, 0.5f, 2.0f, 20);
  // THEN the fused rate moved by at most 1.5 rad/s * 20 ms / 2 s = 0.015 rad/s
  CHECK(std::fabs(e.yaw_rate_radps - 0.5f) <= 0.0151f);
}

TEST_CASE("a wheel spinning free on a bump's far side moves the learnt bias only at the clipped rate") {
  // GIVEN a robot driving straight, then 0.15 s in which one wheel spins: the wheels read 5 rad/s
  // of yaw that the gyro does not (MuJoCo's 3 cm bump at 0.6 m/s: 5-10 rad/s for ~0.15 s)
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  for (int i = 0; i < 1000; ++i) h.update(turning(0.0f, 0.0f));
  const twip::HeadingEstimate e = slip(h, 0.0f, 5.0f, 150);
  // THEN the bias moved by at most 0.05 rad/s * 0.15 s / 2 s = 3.75 mrad/s (unclipped it took
  // 5 * 0.15 / 2 = 0.375, clamped to 0.1 rad/s: a 0.1 rad/s turn for the yaw loop to steer)
  CHECK(std::fabs(e.gyro_bias_radps) <= 0.00376f);
  CHECK(std::fabs(e.yaw_rate_radps) <= 0.00376f);
}

TEST_CASE("the standstill calibration's gyro offsets are taken off before the bias is learnt") {
  // GIVEN a gyro reading 0.05 rad/s too much on z and 0.02 on x, still, for 1 s before the
  // calibration's window ends
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  auto biased = [] {
    HeadingEstimator::Input in = turning(0.0f, 0.2f, 0.05f);
    in.gyro_radps[0] += 0.02f;
    return in;
  };
  for (int i = 0; i < 1000; ++i) h.update(biased());
  CHECK(h.update(biased()).gyro_bias_radps > 0.015f);  // learnt from the wheels meanwhile
  // WHEN the calibration hands its offsets over
  h.set_gyro_bias({0.02f, 0.0f, 0.05f});
  const twip::HeadingEstimate e = h.update(biased());
  // THEN the yaw rate reads 0 at once and the learnt bias starts again from 0
  CHECK(std::fabs(e.yaw_rate_radps) < 1e-4f);
  CHECK(std::fabs(e.gyro_bias_radps) < 1e-5f);
}

TEST_CASE("without an IMU sample the wheels' rate is used, without either the rate is held") {
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  HeadingEstimator::Input in = turning(0.4f, 0.0f);
  in.imu_valid = false;
  CHECK(h.update(in).yaw_rate_radps == doctest::Approx(0.4f).epsilon(1e-5));
  in.wheels_valid = false;
  in.wheel_dphi_radps = {NAN, NAN};
  const twip::HeadingEstimate e = h.update(in);
  CHECK(e.yaw_rate_radps == doctest::Approx(0.4f).epsilon(1e-5));
  CHECK(std::isfinite(e.heading_rad));
  // AND a non-finite gyro counts as no IMU
  in = turning(0.1f, 0.0f);
  in.gyro_radps[2] = INFINITY;
  CHECK(h.update(in).yaw_rate_radps == doctest::Approx(0.1f).epsilon(1e-5));
}

TEST_CASE("the heading wraps to (-pi, pi]") {
  // GIVEN a turn at 2 rad/s for 2 s: 4 rad
  HeadingEstimator::Params p;
  HeadingEstimator h(kRobot, p);
  twip::HeadingEstimate e;
  for (int i = 0; i < 2000; ++i) e = h.update(turning(2.0f, 0.0f));
  // THEN the heading reads 4 - 2 pi
  CHECK(e.heading_rad == doctest::Approx(4.0f - 2.0f * 3.14159265f).epsilon(1e-3));
  h.reset();
  CHECK(h.update(turning(0.0f, 0.0f)).heading_rad == 0.0f);
}
