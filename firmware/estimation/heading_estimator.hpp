#pragma once
// HeadingEstimator: heading psi and yaw rate about the vertical, from the gyro fused with the
// wheels' speed difference.
//
//   HeadingEstimator head(robot, HeadingEstimator::Params{});  // params.validate(robot) == nullptr
//   HeadingEstimator::Input in{frame.imu.gyro_radps, att.theta_b_rad,
//                              {left.velocity_radps, right.velocity_radps}, imu_ok, wheels_ok};
//   const HeadingEstimate h = head.update(in);              // h.heading_rad, h.yaw_rate_radps
//
// Two rate sources (SPEC-drive.md sign convention: counter-clockwise seen from above > 0):
//  - gyro: the vertical component of the body rate, gz cos th_b - gx sin th_b (body x forward,
//    z up the body); immediate and smooth, but offset by the gyro's bias;
//  - wheels: r (dphi_R - dphi_L) / track (the body's pitch rate cancels in the difference);
//    no bias while the wheels roll without slip, but they slip in a hard turn or on a bump.
// The gyro carries the rate, less the standstill calibration's x and z offsets
// (set_gyro_bias); what bias remains is learnt from the difference of the two through a
// first-order filter of time constant bias_tau_s, clamped to max_bias_radps, the difference
// itself clipped to +-max_innovation_radps: a slipping wheel moves the bias by at most
// max_innovation_radps * dt / bias_tau_s a tick. Unclipped, the 3 cm bump's spinning wheel
// (wheels 5-10 rad/s of yaw off the gyro for ~0.15 s, MuJoCo) pushed the bias to 0.03-0.1
// rad/s, which the yaw loop then steered as a turn decaying over bias_tau_s: 0.08-0.14 rad of
// heading, and lqr-epe left the side of the ground 3-6 s later. Without a valid IMU sample the
// wheels' rate is used as is; with neither, the rate is held. The heading integrates the fused
// rate by the trapezoid rule and is wrapped to (-pi, pi].

#include <array>

#include "firmware/model/robot_params.hpp"

namespace twip {

struct HeadingEstimate {
  float heading_rad = 0.0f;           // psi, (-pi, pi]
  float yaw_rate_radps = 0.0f;        // dpsi/dt, fused
  float wheel_yaw_rate_radps = 0.0f;  // the wheels' own estimate
  float gyro_bias_radps = 0.0f;       // the learnt offset of the gyro's vertical rate
};

class HeadingEstimator {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float bias_tau_s = 2.0f;        // s, time constant of the gyro bias learnt from the wheels
    float max_bias_radps = 0.1f;    // rad/s, |bias| clamp (BMI088 zero-rate offset is 0.017)
    float max_innovation_radps = 0.05f;  // rad/s, |gyro - bias - wheels| the bias filter takes (a slip: more)

    const char* validate(const RobotParams& robot) const;  // nullptr, "robot" or the bad field
  };

  struct Input {
    std::array<float, 3> gyro_radps{};     // body frame, as in ImuSample
    float theta_b_rad = 0.0f;              // estimated pitch
    std::array<float, 2> wheel_dphi_radps{};  // [left, right] driver velocities, forward positive
    bool imu_valid = false;                // gyro is a fresh, finite sample
    bool wheels_valid = false;             // both wheel rates are fresh and finite
  };

  // `robot`: the wheel radius r and the track between the wheels.
  HeadingEstimator(const RobotParams& robot, const Params& params)
      : p_(params), r_m_(robot.r), track_m_(robot.track_m) {}
  void reset() {
    est_ = HeadingEstimate{};
    calibrated_x_radps_ = calibrated_z_radps_ = 0.0f;
  }
  // The standstill calibration's gyro offsets (body axes): taken off before the vertical rate
  // is formed; the learnt bias restarts from 0 and is only what remains (drift, the
  // calibration's error).
  void set_gyro_bias(const std::array<float, 3>& bias_radps) {
    calibrated_x_radps_ = bias_radps[0];
    calibrated_z_radps_ = bias_radps[2];
    est_.gyro_bias_radps = 0.0f;
  }
  HeadingEstimate update(const Input& in);

 private:
  Params p_;
  float r_m_;      // m, wheel radius
  float track_m_;  // m, distance between the wheels
  float calibrated_x_radps_ = 0.0f;  // rad/s, the calibration's gyro x offset
  float calibrated_z_radps_ = 0.0f;  // rad/s, and its z offset
  HeadingEstimate est_{};
};

}  // namespace twip
