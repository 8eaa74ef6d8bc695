#include "sim_host/sweep/perturbation.hpp"

#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

const std::array<PerturbationInfo, kPerturbationCount>& perturbation_table() {
  static const PlantRobotParams robot{};
  static const std::array<PerturbationInfo, kPerturbationCount> table{{
      {"m_b", "m_b", "x nominal", 1.0, false},
      {"l_c", "l_c", "x nominal", 1.0, false},
      {"I_b", "I_b", "x nominal", 1.0, false},
      {"c_w", "c_w", "x nominal", 1.0, false},
      {"r", "r", "x nominal", 1.0, false},
      {"payload_mass", "payload_mass", "kg", 0.0, false},
      // At the body's centre of mass the payload changes m_b alone.
      {"payload_height", "payload_height", "m", robot.l_c, false},
      {"gyro_bias_x", "gyro_bias", "rad/s", 0.0, false},
      {"gyro_bias_y", "gyro_bias", "rad/s", 0.0, false},
      {"gyro_bias_z", "gyro_bias", "rad/s", 0.0, false},
      {"accel_bias_x", "accel_bias", "m/s^2", 0.0, false},
      {"accel_bias_y", "accel_bias", "m/s^2", 0.0, false},
      {"accel_bias_z", "accel_bias", "m/s^2", 0.0, false},
      {"misalignment", "misalignment", "rad", 0.0, false},
      {"noise", "noise", "x nominal", 1.0, false},
      {"latency", "latency", "ticks", 0.0, true},
      {"motor_lag", "motor_lag", "s", 0.0, false},
      {"coulomb", "coulomb", "N m", 0.0, false},
      {"torque_limit", "torque_limit", "N m", MotorParams{}.torque_limit_nm, false},
      {"speed", "speed", "m/s", 0.3, false},
  }};
  return table;
}

}  // namespace twip::sim
