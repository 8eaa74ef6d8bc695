#include "firmware/estimation/imu_calibration.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "firmware/estimation/attitude_estimator.hpp"
#include "tests/estimation/eq12_plant.hpp"

using twip::AttitudeEstimator;
using twip::ImuCalibration;
using twip::ImuCalibrationResult;
using twip::ImuCalibrationStatus;

namespace {

constexpr double kG = 9.8;
constexpr float kGf = 9.8f;  // the robot's g the calibration is given

// A BMI088-like sensor on a robot held at pitch theta (gyro 5.5 mrad/s, accel 0.038 m/s^2 per
// sample, as the plant's sensor model), with constant offsets, and an optional sway of the
// stand: pitch theta + sway sin(2 pi 1.5 t).
struct StandImu {
  twip::test::Noise noise{7};
  double theta = 0.2;
  double gyro_bias[3] = {0.0, 0.0, 0.0};
  double accel_bias[3] = {0.0, 0.0, 0.0};
  double sway_rad = 0.0;
  double g = kG;  // m/s^2, the gravity the sensor reads
  int k = 0;

  twip::ImuSample sample() {
    const double t = 0.001 * k++;
    const double w = 2.0 * 3.14159265358979 * 1.5;
    const double th = theta + sway_rad * std::sin(w * t);
    const double rate = sway_rad * w * std::cos(w * t);
    twip::ImuSample s;
    for (int i = 0; i < 3; ++i) s.gyro_radps[i] = static_cast<float>(gyro_bias[i] + noise(0.0055));
    s.gyro_radps[1] += static_cast<float>(rate);
    s.accel_mps2[0] = static_cast<float>(-g * std::sin(th) + accel_bias[0] + noise(0.038));
    s.accel_mps2[1] = static_cast<float>(accel_bias[1] + noise(0.038));
    s.accel_mps2[2] = static_cast<float>(g * std::cos(th) + accel_bias[2] + noise(0.038));
    s.fresh = true;
    return s;
  }
};

ImuCalibrationResult run(ImuCalibration& cal, StandImu& imu, int ticks, bool motors_off = true) {
  ImuCalibrationResult r;
  for (int i = 0; i < ticks; ++i) r = cal.update(imu.sample(), motors_off);
  return r;
}

}  // namespace

TEST_CASE("GIVEN a still robot with a 1 deg/s gyro offset WHEN two 1 s windows pass THEN the offset is found to "
          "the noise's 1/sqrt(N) and the robot may arm") {
  ImuCalibration cal{ImuCalibration::Params{}, kGf};
  cal.reset();
  StandImu imu;
  imu.gyro_bias[0] = -0.01;
  imu.gyro_bias[1] = 0.0175;
  imu.gyro_bias[2] = 0.005;
  // One window: found, but not yet armable.
  ImuCalibrationResult r = run(cal, imu, 999);
  CHECK(r.status == ImuCalibrationStatus::kCollecting);
  CHECK(r.progress == doctest::Approx(0.999f));
  r = run(cal, imu, 1);
  CHECK(r.window_done);
  CHECK(r.valid());
  CHECK_FALSE(r.armable);
  // 5.5 mrad/s / sqrt(1000) = 0.17 mrad/s: 4 sigma is 0.7 mrad/s
  CHECK(std::fabs(r.gyro_bias_radps[0] + 0.01f) < 7e-4f);
  CHECK(std::fabs(r.gyro_bias_radps[1] - 0.0175f) < 7e-4f);
  CHECK(std::fabs(r.gyro_bias_radps[2] - 0.005f) < 7e-4f);
  CHECK(std::fabs(r.gravity_error_mps2) < 0.01f);
  CHECK(r.gyro_spread_radps == doctest::Approx(0.0055).epsilon(0.1));
  r = run(cal, imu, 1000);
  CHECK(r.valid());
  CHECK(r.armable);
  CHECK(r.passed_windows == 2u);
}

TEST_CASE("GIVEN a robot rocked on its stand WHEN a window ends THEN the calibration reports motion and refuses to "
          "arm") {
  ImuCalibration cal{ImuCalibration::Params{}, kGf};
  cal.reset();
  StandImu imu;
  imu.sway_rad = 0.01;  // 0.6 deg at 1.5 Hz: a peak rate of 94 mrad/s, a std of 67 mrad/s
  const ImuCalibrationResult r = run(cal, imu, 3000);
  CHECK(r.status == ImuCalibrationStatus::kMotion);
  CHECK(r.gyro_spread_radps > 0.05f);
  CHECK_FALSE(r.armable);
  // AND once the robot is still again, two clean windows make it armable
  imu.sway_rad = 0.0;
  CHECK(run(cal, imu, 2000).armable);
}

TEST_CASE("GIVEN offsets beyond the BMI088's plausible range WHEN a window ends THEN the status names the sensor "
          "at fault") {
  SUBCASE("gyro") {
    ImuCalibration cal{ImuCalibration::Params{}, kGf};
    cal.reset();
    StandImu imu;
    imu.gyro_bias[2] = 0.15;  // 8.6 deg/s: beyond 5x the datasheet
    const ImuCalibrationResult r = run(cal, imu, 2000);
    CHECK(r.status == ImuCalibrationStatus::kGyroImplausible);
    CHECK_FALSE(r.armable);
  }
  SUBCASE("accelerometer: gravity reads 1 m/s^2 too strong") {
    ImuCalibration cal{ImuCalibration::Params{}, kGf};
    cal.reset();
    StandImu imu;
    imu.theta = 0.0;
    imu.accel_bias[2] = 1.0;
    const ImuCalibrationResult r = run(cal, imu, 2000);
    CHECK(r.status == ImuCalibrationStatus::kGravityImplausible);
    CHECK(r.gravity_error_mps2 == doctest::Approx(1.0).epsilon(0.02));
    CHECK_FALSE(r.armable);
  }
}

TEST_CASE("the motors running freeze the result and a later arming needs a fresh calibration") {
  ImuCalibration cal{ImuCalibration::Params{}, kGf};
  cal.reset();
  StandImu imu;
  imu.gyro_bias[1] = 0.01;
  REQUIRE(run(cal, imu, 2000).armable);
  // WHEN balancing (motors on) with a different reading THEN the found bias is kept
  imu.gyro_bias[1] = 0.05;
  ImuCalibrationResult r = run(cal, imu, 1500, false);
  CHECK(std::fabs(r.gyro_bias_radps[1] - 0.01f) < 7e-4f);
  CHECK_FALSE(r.armable);
  // AND back at a standstill, two new windows are needed
  r = run(cal, imu, 1999);
  CHECK_FALSE(r.armable);
  r = run(cal, imu, 1);
  CHECK(r.armable);
  CHECK(std::fabs(r.gyro_bias_radps[1] - 0.05f) < 7e-4f);
}

TEST_CASE("missing and non-finite samples are not averaged") {
  ImuCalibration cal{ImuCalibration::Params{}, kGf};
  cal.reset();
  StandImu imu;
  twip::ImuSample stale = imu.sample();
  stale.fresh = false;
  twip::ImuSample nan = imu.sample();
  nan.gyro_radps[0] = NAN;
  for (int i = 0; i < 500; ++i) {
    cal.update(stale, true);
    cal.update(nan, true);
  }
  CHECK(cal.result().progress == 0.0f);
  const ImuCalibrationResult r = run(cal, imu, 2000);
  CHECK(r.armable);
  CHECK(std::isfinite(r.gyro_bias_radps[0]));
}

TEST_CASE("Params::validate names the bad field") {
  ImuCalibration::Params p;
  CHECK(p.validate() == nullptr);
  p.window_s = 0.005f;  // five samples
  CHECK(std::string(p.validate()) == "window_s");
  p = ImuCalibration::Params{};
  p.min_windows = 0;
  CHECK(std::string(p.validate()) == "min_windows");
  p = ImuCalibration::Params{};
  p.max_gyro_spread_radps = NAN;
  CHECK(std::string(p.validate()) == "max_gyro_spread_radps");
}

TEST_CASE("GIVEN a robot held still at 0.2 rad with a 0.02 rad/s gyro offset WHEN the calibrated bias seeds the "
          "attitude estimator and the robot balances THEN pitch is right from release, where the estimator's own "
          "integral still carries the offset") {
  // The estimator alone, released after the same 2 s at rest, against the estimator seeded by
  // the calibration; then 5 s balancing still (motors on: kp 0.3 rad/s, ki 0.0225 rad/s^2).
  AttitudeEstimator::Params ap;
  ap.imu_height_m = 0.0f;
  AttitudeEstimator plain(ap, kGf), seeded(ap, kGf);
  plain.reset();
  seeded.reset();
  ImuCalibration cal{ImuCalibration::Params{}, kGf};
  cal.reset();
  StandImu imu;
  imu.gyro_bias[1] = 0.02;
  double worst_plain = 0.0, worst_seeded = 0.0;
  for (int k = 0; k < 7000; ++k) {
    const bool held = k < 2000;
    const twip::ImuSample s = imu.sample();
    const ImuCalibrationResult& r = cal.update(s, held);
    if (r.window_done && r.passed_windows == 1u) seeded.set_gyro_bias(r.gyro_bias_radps);
    AttitudeEstimator::Input in{s};
    in.motors_off = held;
    const double ep = std::fabs(plain.update(in).theta_b_rad - 0.2);
    const double es = std::fabs(seeded.update(in).theta_b_rad - 0.2);
    if (!held) {
      worst_plain = std::max(worst_plain, ep);
      worst_seeded = std::max(worst_seeded, es);
    }
  }
  CHECK(worst_seeded < 0.002);  // 0.11 deg: noise only
  CHECK(worst_plain > 0.003);   // the residual bias of the 1 s rest learning shows as tilt
  CHECK(worst_plain > 2.0 * worst_seeded);
}

TEST_CASE("GIVEN a robot configured for the Moon's gravity (1.62 m/s^2) WHEN its still IMU reads 1.62 THEN the window passes; given the Earth's g the same samples are refused as implausible gravity") {
  StandImu moon;
  moon.g = 1.62;
  ImuCalibration on_moon{ImuCalibration::Params{}, 1.62f};
  on_moon.reset();
  const ImuCalibrationResult r = run(on_moon, moon, 1000);
  CHECK(r.valid());
  CHECK(std::fabs(r.gravity_error_mps2) < 0.01f);
  StandImu moon_again;
  moon_again.g = 1.62;
  ImuCalibration told_earth{ImuCalibration::Params{}, kGf};
  told_earth.reset();
  CHECK(run(told_earth, moon_again, 1000).status == ImuCalibrationStatus::kGravityImplausible);
}
