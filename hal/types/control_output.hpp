#pragma once
// What one control tick produces: the motor command and the telemetry of the tick.

#include <array>
#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip {

enum class Mode : uint8_t { kBoot = 0, kStandby = 1, kBalance = 2, kFault = 3 };

enum class FaultCode : uint8_t {
  kNone = 0,
  kTilt = 1,             // |theta_b| beyond the tilt limit
  kImuStale = 2,         // no fresh IMU sample for more than the staleness limit
  kEncoderStale = 3,     // no fresh encoder sample for more than the staleness limit
  kNonFiniteInput = 4,   // a sensor value is NaN or infinite
  kNonFiniteOutput = 5,  // the controller produced a NaN or infinite torque
  kMotorDriver = 6,      // a motor driver reports an error
  kOverrun = 7,          // the platform reports a loop overrun
  kEstop = 8,            // the operator's emergency stop
  kConfigInvalid = 9,    // the parameters failed validation at boot: the robot never arms
  kRunaway = 10,         // balancing but not tracking: speed, tracking error or pitch estimate (RunawayMonitor)
};

struct ActuatorCommand {
  std::array<float, kWheelCount> torque_nm{};  // per-motor wheel torque, forward positive
  bool enable = false;                          // false: drivers idle, torque is zero
};

struct Telemetry {
  Mode mode = Mode::kBoot;
  FaultCode fault = FaultCode::kNone;
  float theta_b_rad = 0.0f;        // estimated pitch
  float dtheta_b_radps = 0.0f;     // estimated pitch rate
  float theta_w_rad = 0.0f;        // estimated absolute wheel angle
  float dtheta_w_radps = 0.0f;     // estimated absolute wheel rate
  float pos_m = 0.0f;              // path position r * theta_w, less what a wheel slip added (TractionHold)
  float pos_ref_m = 0.0f;          // reference path position
  float vel_mps = 0.0f;            // path speed r * dtheta_w
  float vel_ref_mps = 0.0f;        // reference path speed
  float theta_b_ref_rad = 0.0f;    // pitch reference (EPE estimate, or 0)
  float alpha_hat_rad = 0.0f;      // slope estimate
  float tau_cmd_nm = 0.0f;         // planar torque the controller asked for (sum of both motors)
  bool saturated = false;          // a motor torque was clipped this tick
  bool disarming = false;          // BALANCE after a disarm: ramping to rest, then torque off
  bool arm_ready = false;          // STANDBY, upright and still, arm released: a new arm press balances
  bool tracking_hold = false;      // BALANCE, stopped by the runaway monitor: holding at rest, drive ignored until disarm
  float heading_rad = 0.0f;        // estimated heading psi, counter-clockwise from above positive
  float yaw_rate_radps = 0.0f;     // estimated yaw rate dpsi/dt
  float yaw_rate_ref_radps = 0.0f; // yaw-rate reference
};

struct ControlOutput {
  ActuatorCommand actuator;
  Telemetry telemetry;
};

}  // namespace twip
