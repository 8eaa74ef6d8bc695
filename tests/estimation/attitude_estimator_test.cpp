#include "firmware/estimation/attitude_estimator.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "tests/estimation/eq12_plant.hpp"

using twip::AttitudeEstimator;

namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
constexpr double kDt = 0.001;
constexpr double kG = 9.8;
constexpr float kGf = 9.8f;  // the robot's g the estimator is given

// The IMU on the body axle: body-frame specific force of a body pitched by theta whose axle
// accelerates by a_path along level ground, plus the BMI088 model's per-sample white noise
// (gyro 5.5 mrad/s, accel 0.038 m/s^2) and an optional gyro bias.
struct ImuSim {
  twip::test::Noise noise{11};
  double gyro_bias = 0.0;

  twip::ImuSample sample(double theta, double rate, double a_path) {
    twip::ImuSample s;
    s.gyro_radps[1] = static_cast<float>(rate + gyro_bias + noise(0.0055));
    s.accel_mps2[0] =
        static_cast<float>(a_path * std::cos(theta) - kG * std::sin(theta) + noise(0.038));
    s.accel_mps2[2] =
        static_cast<float>(a_path * std::sin(theta) + kG * std::cos(theta) + noise(0.038));
    s.fresh = true;
    return s;
  }
};

// The IMU on the axle of a body at fixed pitch theta and roll phi (Z-Y-X, attitude_estimator.hpp)
// that yaws at dpsi about the vertical while its axle moves at v on a horizontal circle:
// body rate (-dpsi sin th, dpsi cos th sin phi, dpsi cos th cos phi); specific force gravity's
// g (-sin th, cos th sin phi, cos th cos phi) plus the centripetal v dpsi to the left,
// (0, cos phi, -sin phi) on the body axes; the same white noise as ImuSim on every axis.
struct RolledImuSim {
  twip::test::Noise noise{12};
  double roll_gyro_bias = 0.0;
  double yaw_gyro_bias = 0.0;

  twip::ImuSample sample(double th, double phi, double dpsi, double v) {
    const double st = std::sin(th), ct = std::cos(th), sp = std::sin(phi), cp = std::cos(phi);
    const double lateral = v * dpsi;
    const double rate[3] = {-dpsi * st + roll_gyro_bias, dpsi * ct * sp, dpsi * ct * cp + yaw_gyro_bias};
    const double force[3] = {-kG * st, kG * ct * sp + lateral * cp, kG * ct * cp - lateral * sp};
    twip::ImuSample s;
    for (std::size_t i = 0; i < 3; ++i) {
      s.gyro_radps[i] = static_cast<float>(rate[i] + noise(0.0055));
      s.accel_mps2[i] = static_cast<float>(force[i] + noise(0.038));
    }
    s.fresh = true;
    return s;
  }
};

AttitudeEstimator::Params axle_imu() {
  AttitudeEstimator::Params p;
  p.imu_height_m = 0.0f;  // the simulated sensor sits on the axle
  return p;
}

}  // namespace

TEST_CASE("a static tilt is found from the accelerometer, and the gyro bias calibrated at rest") {
  // GIVEN the robot resting on its stand at 0.3 rad, motors off, with a 1 deg/s gyro bias
  AttitudeEstimator att(axle_imu(), kGf);
  ImuSim imu;
  imu.gyro_bias = 1.0 * kDeg;
  twip::AttitudeEstimate e;
  // WHEN 10 s pass (the rest loop, kp 2 rad/s and ki 1 rad/s^2, is critically damped at 1 rad/s:
  // a bias error decays as (1 + t) exp(-t), to 1e-3 of itself in 10 s)
  for (int i = 0; i < 10000; ++i) {
    AttitudeEstimator::Input in{imu.sample(0.3, 0.0, 0.0)};
    in.motors_off = true;
    e = att.update(in);
  }
  // THEN pitch is within 0.1 deg, the bias within 0.02 deg/s (in balance that residual would
  // cost 2 b / (kp e) = 0.05 deg), and the rest gains were used
  CHECK(e.valid);
  CHECK(e.at_rest);
  CHECK(std::fabs(e.theta_b_rad - 0.3) < 0.1 * kDeg);
  CHECK(std::fabs(e.gyro_bias_radps - imu.gyro_bias) < 0.02 * kDeg);
  CHECK(std::fabs(e.dtheta_b_radps) < 0.03);
}

TEST_CASE("a sinusoidal pitch is tracked through the gyro") {
  // GIVEN a balancing robot (motors on) swaying 0.1 rad at 2 Hz
  AttitudeEstimator att(axle_imu(), kGf);
  ImuSim imu;
  const double w = 2.0 * 3.14159265358979 * 2.0;
  double max_err = 0.0;
  // WHEN 10 s pass
  for (int i = 0; i < 10000; ++i) {
    const double t = i * kDt;
    const double th = 0.1 * std::sin(w * t), dth = 0.1 * w * std::cos(w * t);
    const auto e = att.update(AttitudeEstimator::Input{imu.sample(th, dth, 0.0)});
    if (t > 1.0) max_err = std::fmax(max_err, std::fabs(e.theta_b_rad - th));
  }
  std::printf("2 Hz sway: max pitch error %.4f deg\n", max_err / kDeg);
  // THEN the estimate stays within 0.1 deg: the 5.5 mrad/s per-sample gyro noise, integrated and
  // held by a 0.3 rad/s crossover, has a std of 5.5e-6 rad / sqrt(2 kp dt) = 0.013 deg, and the
  // trapezoid rule's error on this sway is 0.1 rad w^3 dt^2 / 12 per second, negligible
  CHECK(max_err < 0.1 * kDeg);
}

TEST_CASE("with a gyro bias and the motors on, the bias is estimated and the pitch converges") {
  // GIVEN a balancing robot held upright with a 0.1 deg/s gyro bias left after calibration
  AttitudeEstimator att(axle_imu(), kGf);
  ImuSim imu;
  imu.gyro_bias = 0.1 * kDeg;
  twip::AttitudeEstimate e;
  double peak = 0.0;
  // WHEN 60 s pass
  for (int i = 0; i < 60000; ++i) {
    e = att.update(AttitudeEstimator::Input{imu.sample(0.0, 0.0, 0.0)});
    peak = std::fmax(peak, std::fabs(e.theta_b_rad));
  }
  std::printf("0.1 deg/s bias, motors on: peak pitch error %.3f deg, final %.4f deg\n", peak / kDeg,
              e.theta_b_rad / kDeg);
  // THEN the bias is learnt. Critically damped PI: the error is b t exp(-kp t / 2), peaking at
  // 2 b / (kp e) = 0.245 deg; the accel weight w (0.8..1 with this noise) scales kp, so < 0.31 deg
  const double kp = AttitudeEstimator::Params{}.kp_radps;
  CHECK(peak < 2.0 * imu.gyro_bias / (kp * std::exp(1.0)) / 0.8);
  CHECK(std::fabs(e.theta_b_rad) < 0.05 * kDeg);
  CHECK(std::fabs(e.gyro_bias_radps - imu.gyro_bias) < 0.02 * kDeg);
}

TEST_CASE("a 2 m/s^2 push for 1 s moves the pitch estimate by less than the crossover allows") {
  for (const bool compensated : {false, true}) {
    // GIVEN an upright body whose axle accelerates at 2 m/s^2 for 1 s (the accelerometer alone
    // would read atan(2 / 9.8) = 11.5 deg of tilt)
    AttitudeEstimator att(axle_imu(), kGf);
    ImuSim imu;
    double max_err = 0.0;
    for (int i = 0; i < 4000; ++i) {
      const double a = (i >= 2000 && i < 3000) ? 2.0 : 0.0;
      AttitudeEstimator::Input in{imu.sample(0.0, 0.0, a)};
      // WHEN the loop either passes the known path acceleration or does not
      if (compensated) in.path_accel_mps2 = static_cast<float>(a);
      const double err = std::fabs(att.update(in).theta_b_rad);
      if (i >= 2000) max_err = std::fmax(max_err, err);  // from the push on (startup is over)
    }
    std::printf("2 m/s^2 for 1 s, %s: max pitch error %.3f deg\n",
                compensated ? "compensated" : "uncompensated", max_err / kDeg);
    // THEN uncompensated: at most w kp 1 s atan(2/9.8), the first-order bound, where the norm
    // gate's weight is w = 1 - (|f| - g) / 0.3 = 1 - 0.202 / 0.3 = 0.33 (0.4 allows for the
    // 0.038 m/s^2 accel noise in |f|): 0.4 * 0.3 * 11.5 deg = 1.4 deg;
    // compensated: the residual is gyro noise only (0.013 deg std), below 0.1 deg
    const double kp = AttitudeEstimator::Params{}.kp_radps;
    CHECK(max_err < (compensated ? 0.1 * kDeg : 0.4 * kp * 1.0 * std::atan(2.0 / kG)));
  }
}

TEST_CASE("a rolled body yawing at a constant rate keeps its estimated pitch") {
  // GIVEN a balancing robot (motors on) at 0.05 rad of pitch, rolled 10 deg (a 10 deg cross
  // slope), turning on the spot at 0.3 rad/s: its pitch gyro w_y reads dpsi cos th sin phi =
  // 0.052 rad/s with no pitch motion at all (a planar filter integrates that as pitch rate)
  AttitudeEstimator att(axle_imu(), kGf);
  RolledImuSim imu;
  const double th = 0.05, phi = 10.0 * kDeg, dpsi = 0.3;
  double max_pitch_err = 0.0, max_roll_err = 0.0, max_rate = 0.0;
  twip::AttitudeEstimate e;
  // WHEN 30 s pass (1.4 turns)
  for (int i = 0; i < 30000; ++i) {
    e = att.update(AttitudeEstimator::Input{imu.sample(th, phi, dpsi, 0.0)});
    if (i < 1000) continue;  // startup (kp_rest) is over after 1 s
    max_pitch_err = std::fmax(max_pitch_err, std::fabs(e.theta_b_rad - th));
    max_roll_err = std::fmax(max_roll_err, std::fabs(e.roll_rad - phi));
    max_rate = std::fmax(max_rate, std::fabs(e.dtheta_b_radps));
  }
  std::printf("rolled 10 deg, yawing 0.3 rad/s: max pitch error %.4f deg, roll error %.4f deg, |dth| %.4f rad/s\n",
              max_pitch_err / kDeg, max_roll_err / kDeg, max_rate);
  // THEN the pitch stays put within 0.1 deg (gyro noise only; the planar filter before roll,
  // fed these samples without noise, drifted to 37 deg), the roll is found within 0.1 deg, the
  // pitch rate reads no motion beyond the gyro's per-sample noise (5.5 mrad/s std, < 0.03),
  // and no bias is learnt from the turn
  CHECK(max_pitch_err < 0.1 * kDeg);
  CHECK(max_roll_err < 0.1 * kDeg);
  CHECK(max_rate < 0.03);
  CHECK(std::fabs(e.gyro_bias_radps) < 0.02 * kDeg);
}

TEST_CASE("a turn's centripetal acceleration is not read as roll when the path speed is given") {
  for (const bool compensated : {false, true}) {
    // GIVEN an upright robot (0.02 rad of pitch, no roll) driving at 0.5 m/s in a 0.5 rad/s
    // left turn: 0.25 m/s^2 to the left, which the accelerometer alone reads as
    // atan(0.25 / 9.8) = 1.46 deg of roll
    AttitudeEstimator att(axle_imu(), kGf);
    RolledImuSim imu;
    double max_pitch_err = 0.0;
    twip::AttitudeEstimate e;
    // WHEN the loop either passes the path speed or does not, for 20 s
    for (int i = 0; i < 20000; ++i) {
      AttitudeEstimator::Input in{imu.sample(0.02, 0.0, 0.5, 0.5)};
      if (compensated) in.path_speed_mps = 0.5f;
      e = att.update(in);
      if (i >= 1000) max_pitch_err = std::fmax(max_pitch_err, std::fabs(e.theta_b_rad - 0.02));
    }
    std::printf("0.25 m/s^2 turn, %s: final roll %.3f deg, max pitch error %.3f deg\n",
                compensated ? "compensated" : "uncompensated", e.roll_rad / kDeg, max_pitch_err / kDeg);
    if (compensated) {
      // THEN compensated: roll and pitch within 0.1 deg
      CHECK(std::fabs(e.roll_rad) < 0.1 * kDeg);
      CHECK(max_pitch_err < 0.1 * kDeg);
    } else {
      // THEN uncompensated a good part of the 1.46 deg shows as roll, and the roll error
      // (w_z sin of it on the pitch rate) as pitch error: the check that the term matters
      CHECK(e.roll_rad > 0.5 * kDeg);
      CHECK(max_pitch_err > 0.5 * kDeg);
    }
  }
}

TEST_CASE("a roll-gyro bias is learnt with the motors on") {
  // GIVEN a balancing robot, upright and not turning, with an uncalibrated 1 deg/s bias on w_x
  // (the BMI088's zero-rate offset; at 0.1 deg/s the peak would hide in the roll's noise)
  AttitudeEstimator att(axle_imu(), kGf);
  RolledImuSim imu;
  imu.roll_gyro_bias = 1.0 * kDeg;
  twip::AttitudeEstimate e;
  double peak = 0.0;
  // WHEN 60 s pass
  for (int i = 0; i < 60000; ++i) {
    e = att.update(AttitudeEstimator::Input{imu.sample(0.0, 0.0, 0.0, 0.0)});
    if (i >= 1000) peak = std::fmax(peak, std::fabs(e.roll_rad));  // startup (kp_rest) is over
  }
  std::printf("1 deg/s roll-gyro bias, motors on: peak roll error %.4f deg, final %.4f deg\n", peak / kDeg,
              e.roll_rad / kDeg);
  // THEN the error peaks where the startup (kp_rest 2 rad/s, no bias learning, 1 s) leaves
  // it, below b / kp_rest = 0.5 deg, since the motors-on loop (kp_roll 3 rad/s: a bias alone
  // would peak at 2 b / (kp_roll e) = 0.25 deg) only shrinks it; the bias is learnt
  const AttitudeEstimator::Params p;
  CHECK(peak < imu.roll_gyro_bias / p.kp_rest_radps);
  CHECK(std::fabs(e.roll_rad) < 0.05 * kDeg);
  CHECK(std::fabs(e.roll_gyro_bias_radps - imu.roll_gyro_bias) < 0.02 * kDeg);
}

TEST_CASE("a calibrated yaw-gyro offset does not reach a rolled body's pitch rate") {
  for (const bool calibrated : {false, true}) {
    // GIVEN a balancing robot standing rolled 10 deg, its w_z reading a 0.02 rad/s offset,
    // which the pitch rate w_y cos phi - w_z sin phi would see as -3.5 mrad/s
    AttitudeEstimator att(axle_imu(), kGf);
    RolledImuSim imu;
    imu.yaw_gyro_bias = 0.02;
    // WHEN the standstill calibration's mean (the offset itself) is set, or not
    if (calibrated) att.set_gyro_bias({0.0f, 0.0f, 0.02f});
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < 3000; ++i) {
      const auto e = att.update(AttitudeEstimator::Input{imu.sample(0.0, 10.0 * kDeg, 0.0, 0.0)});
      if (i >= 1000) {
        sum += e.dtheta_b_radps;
        ++n;
      }
    }
    const double mean = sum / n;
    std::printf("w_z offset 0.02 rad/s, rolled 10 deg, %s: mean pitch rate %.5f rad/s\n",
                calibrated ? "calibrated" : "uncalibrated", mean);
    // THEN calibrated the pitch rate's mean is the gyro noise's (5.5 mrad/s / sqrt(2000) =
    // 0.12 mrad/s std); uncalibrated the offset shows (the check that the term matters)
    if (calibrated) CHECK(std::fabs(mean) < 5e-4);
    if (!calibrated) CHECK(mean < -2e-3);
  }
}

TEST_CASE("non-finite or missing IMU samples do not poison the state") {
  // GIVEN a settled estimate at 0.2 rad
  AttitudeEstimator att(axle_imu(), kGf);
  ImuSim imu;
  for (int i = 0; i < 2000; ++i) att.update(AttitudeEstimator::Input{imu.sample(0.2, 0.0, 0.0)});
  // WHEN a sample with NaN gyro, then one with infinite accel, then a stale one arrive
  AttitudeEstimator::Input bad{imu.sample(0.2, 0.0, 0.0)};
  bad.imu.gyro_radps[1] = NAN;
  const auto e1 = att.update(bad);
  bad = AttitudeEstimator::Input{imu.sample(0.2, 0.0, 0.0)};
  bad.imu.accel_mps2[2] = INFINITY;
  const auto e2 = att.update(bad);
  bad = AttitudeEstimator::Input{imu.sample(0.2, 0.0, 0.0)};
  bad.imu.fresh = false;
  const auto e3 = att.update(bad);
  // THEN each is reported invalid, the non-finite ones are counted, and the state stays finite
  CHECK_FALSE(e1.valid);
  CHECK_FALSE(e2.valid);
  CHECK_FALSE(e3.valid);
  CHECK(att.rejected_count() == 2);
  CHECK(std::fabs(e3.theta_b_rad - 0.2) < 0.1 * kDeg);
  // AND good samples carry on from there
  const auto e4 = att.update(AttitudeEstimator::Input{imu.sample(0.2, 0.0, 0.0)});
  CHECK(e4.valid);
  CHECK(std::isfinite(e4.gyro_bias_radps));
  CHECK(std::fabs(e4.theta_b_rad - 0.2) < 0.1 * kDeg);
}

TEST_CASE("attitude validate names the bad field") {
  AttitudeEstimator::Params p;
  CHECK(p.validate() == nullptr);
  p.kp_radps = -1.0f;
  CHECK(std::string(p.validate()) == "kp_radps");
  p = {};
  p.accel_norm_tol_mps2 = NAN;
  CHECK(std::string(p.validate()) == "accel_norm_tol_mps2");
}
