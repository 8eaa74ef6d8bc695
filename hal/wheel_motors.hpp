#pragma once
// The two wheel motor drivers, in wheel space: forward-positive torque and counts after
// each motor's gear ratio and mounting direction (the implementation applies them, e.g.
// with firmware/protocol/motor_mapping.hpp for CANSimple drivers).

#include <array>

#include "hal/types/control_output.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip::hal {

class WheelMotors {
 public:
  // Put both drivers in closed-loop torque control (called once at start and after a reset).
  virtual void arm() = 0;
  // Zero torque and put both drivers to idle (stop, fault, shutdown).
  virtual void idle() = 0;
  // Per-wheel torque for this tick; enable = false sends zero torque.
  virtual void write(const ActuatorCommand& command) = 0;
  // Latest sample of each wheel; `fresh` only for what arrived since the previous call,
  // `driver_fault` when a driver reports an error or its heartbeat is missing.
  virtual std::array<WheelSample, kWheelCount> read() = 0;

 protected:
  ~WheelMotors() = default;
};

}  // namespace twip::hal
