#pragma once
// What the platform hands the control loop each tick (DESIGN.md section 3 conventions).
// Values are as the sensors deliver them: SI floats after the driver's own scaling, raw
// encoder counts. The loop never learns whether they came from a plant model, a CAN bus
// or the board's SPI.

#include <array>
#include <cstdint>

namespace twip {

inline constexpr int kWheelCount = 2;
enum WheelIndex : int { kLeftWheel = 0, kRightWheel = 1 };

// IMU body frame: x forward, y to the left, z up along the body (right-handed). Pitch
// forward (theta_b > 0) is a positive rotation about +y, so gyro[1] is dtheta_b.
struct ImuSample {
  std::array<float, 3> gyro_radps{};   // angular rate, body frame
  std::array<float, 3> accel_mps2{};   // specific force (a - g), body frame; upright at rest reads +g on z
  bool fresh = false;                  // a new sample arrived since the previous tick
};

// One wheel motor as its driver reports it, already in the wheel's forward sense (the
// platform applies each motor's direction and gear ratio).
struct WheelSample {
  int32_t count = 0;            // encoder counts of the wheel relative to the body (phi); wraps
  float velocity_radps = 0.0f;  // driver's estimate of dphi/dt, forward positive
  bool fresh = false;           // a new sample arrived since the previous tick
  bool driver_fault = false;    // the driver reports an error (heartbeat error or missing)
};

struct SensorFrame {
  ImuSample imu;
  std::array<WheelSample, kWheelCount> wheel{};
  bool overrun = false;  // the platform reports that the previous tick overran its period
};

}  // namespace twip
