#pragma once
// Motor space (what a CANSimple driver speaks: motor turns, motor Nm, encoder counts, its
// own sense of rotation) <-> wheel space (what the ControlLoop speaks: wheel rad, wheel Nm,
// forward positive). The two motors face each other across the axle, so one of them turns
// backwards for the robot to drive forwards: its direction is -1.

#include <cstdint>

#include "firmware/protocol/can_id_map.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip::protocol {

struct MotorParams {
  uint8_t node_id = kLeftMotorNodeId;  // CANSimple node id, 0..kMaxMotorNodeId (keeps ids below 0x080)
  float gear_ratio = 1.0f;             // motor turns per wheel turn (1 = direct-drive hub motor)
  int8_t direction = 1;                // +1: positive motor rotation drives the wheel forward; -1: mirrored
  int32_t encoder_cpr = 8192;          // encoder counts per motor turn (2048-line quadrature x4)

  // nullptr if valid, else the name of the first bad field.
  const char* validate() const;
};

// The default mounting: left motor as is, right motor mirrored.
constexpr MotorParams left_motor_defaults() { return MotorParams{}; }
constexpr MotorParams right_motor_defaults() {
  MotorParams p;
  p.node_id = kRightMotorNodeId;
  p.direction = -1;
  return p;
}

// Ideal, lossless gearbox: wheel torque = gear_ratio * motor torque.
float motor_torque_from_wheel(const MotorParams& p, float wheel_torque_nm);
float wheel_torque_from_motor(const MotorParams& p, float motor_torque_nm);

// Driver velocity estimate (turns/s of the motor) <-> wheel rate relative to the body.
float wheel_rate_from_motor(const MotorParams& p, float motor_vel_turns_per_s);
float motor_rate_from_wheel(const MotorParams& p, float wheel_rate_radps);

// Encoder counts keep their resolution: the wheel count is the motor count in the wheel's
// forward sense (modulo 2^32, like the counter itself); one wheel turn is
// wheel_counts_per_rev() counts.
int32_t wheel_count_from_motor(const MotorParams& p, int32_t shadow_count);
int32_t motor_count_from_wheel(const MotorParams& p, int32_t wheel_count);
float wheel_counts_per_rev(const MotorParams& p);

// ODrive 0.6 sends no count, only Get_Encoder_Estimates' position in motor turns (float32).
// The count it stands for is the nearest whole count of pos * encoder_cpr, modulo 2^32 like
// a counter. The round trip count -> turns -> count is exact while |count| < 2^22 (float32's
// 24-bit mantissa; 512 motor turns at 8192 counts), coarser beyond.
float motor_pos_turns_from_count(const MotorParams& p, int32_t shadow_count);
int32_t motor_count_from_pos_turns(const MotorParams& p, float pos_turns);

// What a driver's Get_Encoder_Count and Get_Encoder_Estimates amount to for the loop
// (fresh, no fault): the one conversion both the CAN path and the in-process path use.
WheelSample wheel_sample_from_motor(const MotorParams& p, int32_t shadow_count, float motor_vel_turns_per_s);

}  // namespace twip::protocol
