#pragma once
// The chassis's rigid-body motion as a 3D plant knows it, for the IMU model: the body frame
// of hal/types/sensor_frame.hpp (x forward, y left, z up the body), the reference point the
// axle centre. The planar plant has none (its IMU truth follows from PlantState with roll 0).

#include <array>

namespace twip::sim {

struct BodyMotion {
  std::array<double, 3> rate_radps{};              // angular velocity, body frame (what a gyro reads)
  std::array<double, 3> rate_accel_radps2{};       // d/dt of rate_radps, average over the last tick
  std::array<double, 3> axle_specific_force_mps2{};  // axle's acceleration (last tick's average) minus gravity, body frame
};

}  // namespace twip::sim
