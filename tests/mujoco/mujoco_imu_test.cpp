#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "sim_host/mujoco/mujoco_plant.hpp"
#include "sim_host/plant/sensors/imu_model.hpp"

using namespace twip::sim;

// The IMU truth the plant hands the sensor model (body rate, and the specific force at the
// mount from the axle's over the tick) against MuJoCo's own gyro and accelerometer at the
// imu site (0.05 m up the body, the sensor model's default mount), which MuJoCo evaluates
// at the start of the tick's last 0.5 ms step.
TEST_CASE("GIVEN the free body released on a 10 deg cross slope WHEN it tips THEN its IMU truth is MuJoCo's own gyro and accelerometer") {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  c.mujoco.free_body = true;
  c.mujoco.cross_slope_rad = 10.0 * 3.14159265358979 / 180.0;
  MujocoPlant plant(c, 0.0, PlantState{0.0, 0.05, 0.0, 0.0});
  const ImuModel imu(ImuModel::Params{}, 1);
  REQUIRE(imu.params().mount_along_m == doctest::Approx(0.05));
  double max_rate = 0.0, max_force = 0.0;
  std::array<double, 3> first{};
  for (int k = 0; k < 300; ++k) {
    plant.step({0.0, 0.0});
    const BodyMotion b = *plant.body_motion();
    const std::array<double, 3> f = imu.true_specific_force(b);
    if (k == 20) first = f;
    if (k < 20) continue;  // the touch-down's contact transient
    for (std::size_t i = 0; i < 3; ++i) {
      max_rate = std::max(max_rate, std::fabs(b.rate_radps[i] - plant.mj_gyro()[i]));
      max_force = std::max(max_force, std::fabs(f[i] - plant.mj_accel()[i]));
    }
  }
  MESSAGE("max |rate - mj gyro| " << max_rate << " rad/s, max |f - mj accel| " << max_force << " m/s^2");
  // THEN the rolled body reads gravity's g sin(10 deg) cos(pitch) = 1.70 m/s^2 on y,
  CHECK(first[1] == doctest::Approx(9.8 * std::sin(c.mujoco.cross_slope_rad) * std::cos(0.05)).epsilon(0.02));
  // AND the truth and MuJoCo's sensors differ by what half a step (and the tick average) of a
  // 0.3 s fall from rest makes (measured 0.0010 rad/s and 0.0020 m/s^2)
  CHECK(max_rate < 0.005);
  CHECK(max_force < 0.01);
}
