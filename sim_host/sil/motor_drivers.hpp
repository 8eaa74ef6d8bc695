#pragma once
// The two wheel motor drivers as the firmware sees them over CAN, for the in-process loop.
// Every value that crosses between plant and firmware takes the exact path it takes on the
// bus (firmware/protocol/motor_mapping.hpp, ODrive CANSimple payloads are float32/int32):
//   encoder  plant wheel count  -> motor shadow count (int32, direction applied)
//            [0.6: -> position in motor turns (float32, Get_Encoder_Estimates) -> count]
//            plant wheel dphi/dt -> motor turns/s (float32) -> wheel_sample_from_motor
//   torque   firmware wheel N m -> motor N m (float32, Set_Input_Torque) -> wheel N m
//            (wheel_torque_from_motor) -> the plant, as double
// So a lockstep HIL run, whose twip-plant encodes the same numbers into frames, hands the
// firmware bit-identical floats. The default mounting is left as is, right mirrored.

#include <array>

#include "firmware/protocol/motor_mapping.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip::sim {

// What a driver puts on the bus for one wheel (Get_Encoder_Count, Get_Encoder_Estimates).
struct MotorFeedback {
  int32_t shadow_count = 0;          // encoder counts, motor sense (Get_Encoder_Count, 0.5)
  float pos_turns = 0.0f;            // position estimate, motor turns (Get_Encoder_Estimates)
  float velocity_turns_per_s = 0.0f; // driver velocity estimate, motor sense
};

class MotorDrivers {
 public:
  struct Params {
    protocol::MotorParams left = protocol::left_motor_defaults();
    protocol::MotorParams right = protocol::right_motor_defaults();
    protocol::odrive::Generation generation = protocol::odrive::Generation::k06;  // the drivers' firmware

    // Both motors with `encoder_cpr` counts per motor turn (gear 1: per wheel turn).
    static Params with_encoder_cpr(int32_t encoder_cpr);
    // nullptr, or "left.<field>" / "right.<field>", or "wheel_counts_per_rev" when the two
    // wheels would count a revolution differently (the odometry has one resolution).
    const char* validate() const;
  };

  explicit MotorDrivers(const Params& params) : p_(params) {}

  // The encoder resolution the firmware's WheelOdometry must use, counts per wheel turn.
  int32_t wheel_counts_per_rev() const;

  // Plant side: a wheel-space sample of the encoder model as the driver reports it.
  MotorFeedback feedback(int wheel, const WheelSample& plant_sample) const;
  // Firmware side: the SensorFrame's wheel samples, decoded from the drivers' feedback.
  std::array<WheelSample, kWheelCount> decode(const std::array<MotorFeedback, kWheelCount>& fb) const;
  // Both halves: the plant's wheel samples as the firmware receives them.
  std::array<WheelSample, kWheelCount> report(const std::array<WheelSample, kWheelCount>& plant) const;

  // Firmware side: per-motor wheel torque -> the motor torque put on the bus.
  std::array<float, kWheelCount> motor_torque(const std::array<float, kWheelCount>& wheel_nm) const;
  // Plant side: the motor torque from the bus -> the wheel torque the plant applies.
  std::array<double, kWheelCount> wheel_torque(const std::array<float, kWheelCount>& motor_nm) const;
  // Both halves.
  std::array<double, kWheelCount> apply(const std::array<float, kWheelCount>& wheel_nm) const {
    return wheel_torque(motor_torque(wheel_nm));
  }

  const Params& params() const { return p_; }

 private:
  const protocol::MotorParams& motor(int wheel) const { return wheel == kLeftWheel ? p_.left : p_.right; }

  Params p_;
};

}  // namespace twip::sim
