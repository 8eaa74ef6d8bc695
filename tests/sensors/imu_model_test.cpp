#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "firmware/loop/sensor_scaling.hpp"
#include "sim_host/plant/sensors/imu_model.hpp"

using twip::kAccelLsbMps2;
using twip::kGyroLsbRadps;
using twip::sim::ImuModel;
using twip::sim::PlantKinematics;
using twip::sim::PlantState;

namespace {

// A noise-free, bias-free IMU: what is left is physics and quantisation.
ImuModel::Params ideal() {
  ImuModel::Params p;
  p.gyro_noise_density = 0.0;
  p.accel_noise_density = 0.0;
  return p;
}

constexpr double kHalfAccelLsb = 0.5 * static_cast<double>(kAccelLsbMps2);
constexpr double kHalfGyroLsb = 0.5 * static_cast<double>(kGyroLsbRadps);

// A sensor 0.30 m up and 0.04 m ahead of the body axis, the body at 0.2 rad turning at 2 rad/s
// and accelerating at 5 rad/s^2, the axle accelerating (1.5, -0.7) m/s^2.
struct LeverArmCase {
  ImuModel::Params params;
  PlantState state;
  PlantKinematics kin;
};

LeverArmCase lever_arm_case() {
  LeverArmCase c{ideal(), PlantState{}, PlantKinematics{}};
  c.params.mount_along_m = 0.30;
  c.params.mount_forward_m = 0.04;
  c.state.theta_b = 0.2;
  c.state.dtheta_b = 2.0;
  c.kin.ddtheta_b_radps2 = 5.0;
  c.kin.axle_accel_x_mps2 = 1.5;
  c.kin.axle_accel_z_mps2 = -0.7;
  return c;
}

}  // namespace

TEST_CASE("accelerometer reads +g on z when upright at rest") {
  // GIVEN an ideal IMU on a robot standing still and upright
  ImuModel imu(ideal(), 1);
  // WHEN it is sampled
  const auto s = imu.update(PlantState{}, PlantKinematics{});
  // THEN the specific force is +g up the body axis and nothing else, to half an LSB
  CHECK(std::fabs(s.accel_mps2[0]) <= kHalfAccelLsb);
  CHECK(std::fabs(s.accel_mps2[2] - 9.8) <= kHalfAccelLsb);
  CHECK(s.accel_mps2[1] == 0.0f);
  CHECK(s.gyro_radps == std::array<float, 3>{0.0f, 0.0f, 0.0f});
  CHECK(s.fresh);
}

TEST_CASE("accelerometer reads -g sin(theta_b) on x and g cos(theta_b) on z when tilted at rest") {
  for (double theta : {-0.6, -0.2, 0.1, 0.35, 1.0}) {
    // GIVEN the body held still at pitch theta (forward positive)
    ImuModel imu(ideal(), 1);
    PlantState st;
    st.theta_b = theta;
    // WHEN it is sampled
    const auto s = imu.update(st, PlantKinematics{});
    // THEN gravity's reaction projects onto the tilted axes: body x points forward-down
    CHECK(std::fabs(s.accel_mps2[0] - (-9.8 * std::sin(theta))) <= kHalfAccelLsb);
    CHECK(std::fabs(s.accel_mps2[2] - 9.8 * std::cos(theta)) <= kHalfAccelLsb);
  }
}

TEST_CASE("accelerometer feels its mount point's own acceleration, not only gravity") {
  // GIVEN a sensor 0.30 m up and 0.04 m ahead of the body axis, body at 0.2 rad turning at
  // 2 rad/s and accelerating at 5 rad/s^2, axle accelerating (1.5, -0.7) m/s^2
  const LeverArmCase lc = lever_arm_case();
  const PlantState& st = lc.state;
  const PlantKinematics& k = lc.kin;
  ImuModel imu(lc.params, 1);
  // WHEN it is sampled
  const auto s = imu.update(st, k);
  // THEN it reads the rigid-body acceleration of that point minus gravity, in body axes,
  // computed here independently by finite-differencing the point's world position twice
  const double a = 0.30, f = 0.04, th0 = 0.2, w = 2.0, al = 5.0;
  auto pos = [&](double t) {  // world (x, z) of the point at time t after the sample
    const double th = th0 + w * t + 0.5 * al * t * t;
    return std::array<double, 2>{1.5 * t * t / 2 + a * std::sin(th) + f * std::cos(th),
                                 -0.7 * t * t / 2 + a * std::cos(th) - f * std::sin(th)};
  };
  const double h = 1e-4;
  const auto pm = pos(-h), p0 = pos(0), pp = pos(h);
  const double ax = (pp[0] - 2 * p0[0] + pm[0]) / (h * h);
  const double az = (pp[1] - 2 * p0[1] + pm[1]) / (h * h) + 9.8;
  const double fx = ax * std::cos(th0) - az * std::sin(th0);
  const double fz = ax * std::sin(th0) + az * std::cos(th0);
  // (finite-difference error ~ h^2 * d4x ~ 1e-7, well inside half an LSB = 9e-4)
  CHECK(std::fabs(s.accel_mps2[0] - fx) <= kHalfAccelLsb + 1e-6);
  CHECK(std::fabs(s.accel_mps2[2] - fz) <= kHalfAccelLsb + 1e-6);
  // AND the gyro reads the pitch rate on y
  CHECK(std::fabs(s.gyro_radps[1] - 2.0) <= kHalfGyroLsb);
  // AND the reading differs from gravity alone by far more than the quantisation
  CHECK(std::fabs(s.accel_mps2[0] - (-9.8 * std::sin(th0))) > 0.5);
}

TEST_CASE("gyro bias and noise have the configured mean and standard deviation") {
  // GIVEN a default-noise gyro (0.014 deg/s/sqrt(Hz) at 1 kHz) with a 0.01 rad/s bias on y
  ImuModel::Params p;
  p.gyro_bias_radps = {0.0, 0.01, 0.0};
  ImuModel imu(p, 42);
  // WHEN 20000 samples are taken at rest
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double g = imu.update(PlantState{}, PlantKinematics{}).gyro_radps[1];
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / n;
  const double stdev = std::sqrt(sum2 / n - mean * mean);
  // THEN sigma = density * sqrt(500 Hz) with the quantisation's LSB^2/12 added in quadrature
  const double lsb = static_cast<double>(kGyroLsbRadps);
  const double sigma = std::sqrt(std::pow(p.gyro_noise_density * std::sqrt(500.0), 2) + lsb * lsb / 12);
  CHECK(sigma == doctest::Approx(5.47e-3).epsilon(0.01));
  // the sample std of 20000 normals is within 3% of sigma (its own spread is 0.5%)
  CHECK(stdev == doctest::Approx(sigma).epsilon(0.03));
  // the mean is the bias within 4 standard errors (sigma / sqrt(n) = 3.9e-5)
  CHECK(std::fabs(mean - 0.01) < 4 * sigma / std::sqrt(double(n)));
}

TEST_CASE("readings are whole LSBs and saturate at the int16 range") {
  // GIVEN an ideal IMU and an axle accelerating at 100 m/s^2 (beyond +-6 g) with the body
  // turning at 40 rad/s (beyond +-2000 deg/s)
  ImuModel::Params p = ideal();
  p.mount_along_m = 0.0;
  ImuModel imu(p, 1);
  PlantState st;
  st.dtheta_b = 40.0;
  PlantKinematics k;
  k.axle_accel_x_mps2 = 100.0;
  const auto s = imu.update(st, k);
  // THEN each reading is the full-scale count times its LSB
  CHECK(s.accel_mps2[0] == 32767.0f * kAccelLsbMps2);
  CHECK(s.gyro_radps[1] == 32767.0f * kGyroLsbRadps);
  // AND a moderate reading is an exact whole number of LSBs
  ImuModel imu2(ideal(), 1);
  PlantState tilted;
  tilted.theta_b = 0.123;
  tilted.dtheta_b = 0.4567;
  const auto q = imu2.update(tilted, PlantKinematics{});
  for (float v : {q.accel_mps2[0], q.accel_mps2[2]}) {
    const float c = v / kAccelLsbMps2;
    CHECK(std::fabs(c - std::nearbyint(c)) < 1e-3f);
  }
  const float gc = q.gyro_radps[1] / kGyroLsbRadps;
  CHECK(std::fabs(gc - std::nearbyint(gc)) < 1e-3f);
}

TEST_CASE("latency delays the samples by the configured number of ticks") {
  // GIVEN an ideal IMU with 3 ticks of latency, at rest for 5 ticks and then turning at 1 rad/s
  ImuModel::Params p = ideal();
  p.latency_ticks = 3;
  ImuModel imu(p, 1);
  PlantState st;
  std::vector<float> rates;
  for (int i = 0; i < 10; ++i) {
    st.dtheta_b = i < 5 ? 0.0 : 1.0;
    rates.push_back(imu.update(st, PlantKinematics{}).gyro_radps[1]);
  }
  // THEN the turn shows up 3 ticks after it began, not before
  CHECK(rates[7] == 0.0f);
  CHECK(std::fabs(rates[8] - 1.0f) <= static_cast<float>(kHalfGyroLsb));
  CHECK(std::fabs(rates[9] - 1.0f) <= static_cast<float>(kHalfGyroLsb));
}

TEST_CASE("validate names the bad IMU field") {
  ImuModel::Params p;
  CHECK(p.validate() == nullptr);
  p.latency_ticks = -1;
  REQUIRE(p.validate() != nullptr);
  CHECK(std::string(p.validate()) == "latency_ticks");
  p = {};
  p.accel_noise_density = NAN;
  CHECK(std::string(p.validate()) == "accel_noise_density");
}

TEST_CASE("a 3D plant's body motion at roll 0 reads as the same planar motion does") {
  // GIVEN the planar motion above (sensor 0.30 m up and 0.04 m ahead, body at 0.2 rad turning
  // at 2 rad/s and 5 rad/s^2, axle accelerating (1.5, -0.7) m/s^2), and the same motion as a
  // 3D plant reports it: body rate (0, 2, 0), its change (0, 5, 0) and the axle's specific
  // force R^T (a + g z) on the pitched axes (x = (cos th, -sin th), z = (sin th, cos th))
  const LeverArmCase lc = lever_arm_case();
  const PlantState& st = lc.state;
  const PlantKinematics& k = lc.kin;
  ImuModel planar(lc.params, 1), spatial(lc.params, 1);
  twip::sim::BodyMotion b;
  b.rate_radps = {0.0, 2.0, 0.0};
  b.rate_accel_radps2 = {0.0, 5.0, 0.0};
  const double c = std::cos(0.2), s = std::sin(0.2), fz = -0.7 + 9.8;
  b.axle_specific_force_mps2 = {1.5 * c - fz * s, 0.0, 1.5 * s + fz * c};
  // WHEN both are sampled
  const auto a = planar.update(st, k);
  const auto q = spatial.update(st, k, b);
  // THEN the readings agree to an LSB (the planar model's lever arm, derived in the pitch
  // plane, and the 3D one, dw x r + w x (w x r), are the same physics)
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::fabs(a.accel_mps2[i] - q.accel_mps2[i]) <= 2.0 * kHalfAccelLsb);
    CHECK(std::fabs(a.gyro_radps[i] - q.gyro_radps[i]) <= 2.0 * kHalfGyroLsb);
  }
}

TEST_CASE("a 3D plant's roll and yaw reach the gyro and the accelerometer's y axis") {
  // GIVEN a body rolled 10 deg (left side up) at rest, yawing at 0.3 rad/s: gravity reads
  // g sin(phi) on y, and the body rate is what the plant says (a sensor on the axle)
  ImuModel::Params p = ideal();
  p.mount_along_m = 0.0;
  ImuModel imu(p, 1);
  const double phi = 10.0 * 3.14159265358979 / 180.0;
  twip::sim::BodyMotion b;
  b.rate_radps = {0.0, 0.3 * std::sin(phi), 0.3 * std::cos(phi)};
  b.axle_specific_force_mps2 = {0.0, 9.8 * std::sin(phi), 9.8 * std::cos(phi)};
  // WHEN sampled (the planar state says nothing of the roll)
  const auto s = imu.update(PlantState{}, PlantKinematics{}, b);
  // THEN y carries the roll's gravity and the yaw rate's share, z the rest
  CHECK(std::fabs(s.accel_mps2[1] - 9.8 * std::sin(phi)) <= kHalfAccelLsb);
  CHECK(std::fabs(s.accel_mps2[2] - 9.8 * std::cos(phi)) <= kHalfAccelLsb);
  CHECK(std::fabs(s.gyro_radps[1] - 0.3 * std::sin(phi)) <= kHalfGyroLsb);
  CHECK(std::fabs(s.gyro_radps[2] - 0.3 * std::cos(phi)) <= kHalfGyroLsb);
}

TEST_CASE("the planar plant's turn reads its centripetal acceleration on y") {
  // GIVEN the planar plant in a left turn with v dpsi = 0.15 m/s^2
  ImuModel imu(ideal(), 1);
  PlantKinematics k;
  k.axle_lateral_accel_mps2 = 0.15;
  // WHEN sampled
  const auto s = imu.update(PlantState{}, k);
  // THEN y reads it (to the left, positive)
  CHECK(std::fabs(s.accel_mps2[1] - 0.15) <= kHalfAccelLsb);
}
