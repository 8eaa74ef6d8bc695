#pragma once
// ImuCalibration: the standstill calibration an operator relies on before arming. While the
// motors are off it averages the gyro and the accelerometer over windows of window_s and
// judges each finished window: still enough (per-axis standard deviation under the motion
// limits) and plausible for a BMI088 (gyro offset, and gravity's magnitude as read). The last
// finished window decides: the robot may be armed only while it passed (ImuCalibration::valid).
//
//   ImuCalibration cal(ImuCalibration::Params{}, robot.g);     // params.validate() == nullptr
//   const ImuCalibrationResult& r = cal.update(frame.imu, mode != Mode::kBalance);
//   if (r.window_done && r.valid()) attitude.set_gyro_bias(r.gyro_bias_radps);
//
// Why a window average and not only the attitude estimator's integral term: the average of N
// still samples has the white-noise error sigma / sqrt(N) (5.5 mrad/s / sqrt(1000) = 0.17 mrad/s
// for one second of a BMI088), is finished at a known time, and comes with the evidence (the
// spread) that the robot really was still. An accelerometer offset along the body x axis
// cannot be told apart from a tilt in one still pose, so only gravity's magnitude is checked.
// With the motors on the result is frozen: calibration is a standstill measurement.

#include <array>
#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip {

enum class ImuCalibrationStatus : uint8_t {
  kCollecting = 0,         // no window finished yet
  kValid = 1,              // the last window was still and plausible
  kMotion = 2,             // the last window's spread exceeded a motion limit
  kGyroImplausible = 3,    // a gyro axis offset beyond max_gyro_bias_radps
  kGravityImplausible = 4, // | |mean f| - g | beyond max_gravity_error_mps2
};

struct ImuCalibrationResult {
  ImuCalibrationStatus status = ImuCalibrationStatus::kCollecting;
  std::array<float, 3> gyro_bias_radps{};  // mean gyro of the last valid window, body axes
  std::array<float, 3> accel_mean_mps2{};  // mean specific force of the last valid window
  float gravity_error_mps2 = 0.0f;  // |mean f| - g of the last finished window
  float gyro_spread_radps = 0.0f;   // largest per-axis gyro std of the last finished window
  float accel_spread_mps2 = 0.0f;   // largest per-axis accel std of the last finished window
  float progress = 0.0f;            // 0..1, share of the current window collected
  uint32_t passed_windows = 0;      // consecutive windows that passed, up to the last finished one
  bool window_done = false;         // a window finished on this update
  bool armable = false;             // passed_windows >= min_windows
  bool valid() const { return status == ImuCalibrationStatus::kValid; }
};

class ImuCalibration {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float window_s = 1.0f;                // s, still samples averaged per window
    // Passed windows before arming. Two: the pitch settles for one window on the seeded bias
    // (the rest crossover of 2 rad/s takes an error to e^-2 of itself in 1 s).
    uint32_t min_windows = 2;
    float max_gyro_bias_radps = 0.1f;     // rad/s, per axis (BMI088 +-1 deg/s, x5; the estimator's clamp)
    float max_gravity_error_mps2 = 0.8f;  // m/s^2, | |f| - g | (BMI088 +-20 mg per axis, x2, on three axes)
    float max_gyro_spread_radps = 0.02f;  // rad/s, per-axis std above which the robot moved (noise 5.5e-3)
    float max_accel_spread_mps2 = 0.2f;   // m/s^2, per-axis std above which the robot moved (noise 0.038)
    const char* validate() const;
  };

  // g_mps2: the robot's gravity (RobotParams::g), what the accelerometer reads at rest.
  ImuCalibration(const Params& params, float g_mps2);
  void reset();
  // motors_off: the robot stands still on its own or on a stand; otherwise the result is held.
  const ImuCalibrationResult& update(const ImuSample& imu, bool motors_off);
  const ImuCalibrationResult& result() const { return result_; }
  bool valid() const { return result_.valid(); }

 private:
  void finish_window();
  void restart_window();

  Params params_;
  float g_mps2_;  // m/s^2, the robot's gravity
  uint32_t window_samples_ = 0;
  ImuCalibrationResult result_{};
  uint32_t n_ = 0;                 // samples in the current window
  std::array<float, 6> mean_{};    // running mean, gyro xyz then accel xyz (Welford)
  std::array<float, 6> m2_{};      // running sum of squared deviations (Welford)
};

}  // namespace twip
