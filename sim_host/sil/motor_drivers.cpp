#include "sim_host/sil/motor_drivers.hpp"

#include <cmath>

namespace twip::sim {

MotorDrivers::Params MotorDrivers::Params::with_encoder_cpr(int32_t encoder_cpr) {
  Params p;
  p.left.encoder_cpr = encoder_cpr;
  p.right.encoder_cpr = encoder_cpr;
  return p;
}

const char* MotorDrivers::Params::validate() const {
  if (left.validate() != nullptr) return "left";
  if (right.validate() != nullptr) return "right";
  if (protocol::wheel_counts_per_rev(left) != protocol::wheel_counts_per_rev(right)) return "wheel_counts_per_rev";
  const float cpr = protocol::wheel_counts_per_rev(left);
  // The odometry counts whole counts per wheel turn in an int32.
  if (!(cpr >= 1.0f && cpr < 2147483648.0f) || cpr != std::floor(cpr)) return "wheel_counts_per_rev";
  return nullptr;
}

int32_t MotorDrivers::wheel_counts_per_rev() const {
  return static_cast<int32_t>(protocol::wheel_counts_per_rev(p_.left));
}

MotorFeedback MotorDrivers::feedback(int wheel, const WheelSample& plant_sample) const {
  const protocol::MotorParams& m = motor(wheel);
  MotorFeedback fb;
  fb.shadow_count = protocol::motor_count_from_wheel(m, plant_sample.count);
  fb.pos_turns = protocol::motor_pos_turns_from_count(m, fb.shadow_count);
  fb.velocity_turns_per_s = protocol::motor_rate_from_wheel(m, plant_sample.velocity_radps);
  return fb;
}

std::array<WheelSample, kWheelCount> MotorDrivers::decode(const std::array<MotorFeedback, kWheelCount>& fb) const {
  std::array<WheelSample, kWheelCount> out{};
  for (int i = 0; i < kWheelCount; ++i) {
    // The count the firmware gets: 0.5 sends it, 0.6 only the position it stands for.
    const int32_t count = p_.generation == protocol::odrive::Generation::k05
                              ? fb[i].shadow_count
                              : protocol::motor_count_from_pos_turns(motor(i), fb[i].pos_turns);
    out[i] = protocol::wheel_sample_from_motor(motor(i), count, fb[i].velocity_turns_per_s);
  }
  return out;
}

std::array<WheelSample, kWheelCount> MotorDrivers::report(const std::array<WheelSample, kWheelCount>& plant) const {
  std::array<MotorFeedback, kWheelCount> fb{};
  for (int i = 0; i < kWheelCount; ++i) fb[i] = feedback(i, plant[i]);
  std::array<WheelSample, kWheelCount> out = decode(fb);
  for (int i = 0; i < kWheelCount; ++i) {
    out[i].fresh = plant[i].fresh;
    out[i].driver_fault = plant[i].driver_fault;
  }
  return out;
}

std::array<float, kWheelCount> MotorDrivers::motor_torque(const std::array<float, kWheelCount>& wheel_nm) const {
  return {protocol::motor_torque_from_wheel(p_.left, wheel_nm[kLeftWheel]),
          protocol::motor_torque_from_wheel(p_.right, wheel_nm[kRightWheel])};
}

std::array<double, kWheelCount> MotorDrivers::wheel_torque(const std::array<float, kWheelCount>& motor_nm) const {
  return {static_cast<double>(protocol::wheel_torque_from_motor(p_.left, motor_nm[kLeftWheel])),
          static_cast<double>(protocol::wheel_torque_from_motor(p_.right, motor_nm[kRightWheel]))};
}

}  // namespace twip::sim
