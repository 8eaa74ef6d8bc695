#pragma once
// AttitudeEstimator: body pitch theta_b, its rate, and roll from the IMU (gyro + accelerometer).
//
//   AttitudeEstimator att(AttitudeEstimator::Params{}, robot.g);  // params.validate() == nullptr
//   AttitudeEstimator::Input in{frame.imu};
//   in.motors_off = (mode != Mode::kBalance);                 // allows standstill calibration
//   in.path_accel_mps2 = r * ddtheta_w;  in.pitch_accel_radps2 = ddtheta_b;  // optional
//   in.path_speed_mps = r * dtheta_w;                         // optional (a turn's v dpsi)
//   const AttitudeEstimate est = att.update(in);              // est.theta_b_rad,
//   est.dtheta_b_radps, est.roll_rad
//
// Angles: yaw psi, pitch theta_b, roll phi in that order (Z-Y-X), body axes of
// hal/types/sensor_frame.hpp (x forward, y left along the axle, z up the body); roll > 0 is
// a positive rotation about x, the left side up. Body rate from the Euler rates:
//   w_x = dphi - dpsi sin th,  w_y = dth cos phi + dpsi cos th sin phi,
//   w_z = -dth sin phi + dpsi cos th cos phi,
// so the pitch rate is dth = w_y cos phi - w_z sin phi (a rolled body that yaws reads
// dpsi sin phi on w_y: 0.05 rad/s turning at 0.3 rad/s on a 10 deg cross slope), and
// dphi = w_x + (w_y sin phi + w_z cos phi) tan th, dpsi = (w_y sin phi + w_z cos phi) / cos th.
// Gravity alone reads g (-sin th, cos th sin phi, cos th cos phi), so the accelerometer's
// roll is atan2(f_y, f_z) and its pitch atan2(-f_x, f_y sin phi + f_z cos phi).
// theta_b is the pitch gravity's torque about the axle follows (m g l sin th) and the one a
// 3D plant reports; on flat ground without a turn roll stays 0 and this is the planar filter.
//
// Why a complementary filter with an integral (bias) term rather than a Kalman filter: for a
// single axis the Kalman filter on [angle, gyro bias] with constant noise settles in seconds to
// exactly this structure, a proportional correction kp and an integral correction ki. The
// accelerometer's error here is not white noise but the body's own acceleration (a 2 m/s^2
// push reads as 11.5 deg of tilt), so the optimality a Kalman filter would claim does not hold;
// what matters is the crossover frequency kp (below it the accelerometer is believed, above it
// the gyro), which this form exposes directly, and it costs a few dozen flops per axis.
// Roll has the same structure (its own bias on w_x) and a higher crossover, kp_roll 3 rad/s:
// balancing accelerates the sensor along x and z, not across the axle, where only a turn's
// v dpsi (compensated) and the ground act. And a yaw rate couples the two: the Euler rates
// turn a pitch error e into a roll rate dpsi e and a roll error back into pitch rate, a
// rotation at dpsi that the crossovers damp; with kp_roll well above the turn rates (0.5
// rad/s on turn-sine) a pitch error's share in roll is dpsi / kp_roll. On the planar plant
// (true roll 0) turn-sine's rms position error moved by +1.1 % (lqr-epe, seed 1) at kp_roll
// = kp = 0.3 rad/s, by +0.6 % at 1 rad/s and by 0.0 % at 3 rad/s.
//
// Defences against the body's own acceleration, in order:
//  1. known acceleration subtracted: the axle's path acceleration (r ddtheta_w along the slope)
//     and the sensor's rotation about the axle (imu_height_m * ddtheta_b, -imu_height_m dth_b^2)
//     in the pitch plane, and a turn's centripetal acceleration v dpsi across it, rolled by phi;
//  2. the correction is de-weighted linearly to zero as | |f| - g | grows to accel_norm_tol_mps2;
//  3. a low crossover kp (0.3 rad/s): a residual tilt error e_a moves the estimate at most
//     kp * e_a per second, and the accelerometer's angle error is clipped to max_error_rad.
// Gyro bias: estimated by the integral term; at standstill with the motors off (STANDBY) the
// gains switch to kp_rest/ki_rest so a bias of 1 deg/s is calibrated in a few seconds. With the
// motors on, a bias step b peaks at 2 b / (kp e) of pitch error (0.25 deg for 0.1 deg/s).
// The estimate starts at the first sample's accelerometer pitch and roll and uses kp_rest for
// startup_s, so one noisy first sample does not linger. The gyro is integrated by the trapezoid
// rule, so the estimate refers to the sample's own time.
// Non-finite or missing samples never reach the state: they are counted and reported.

#include <array>
#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip {

struct AttitudeEstimate {
  float theta_b_rad = 0.0f;      // pitch, forward positive
  float dtheta_b_radps = 0.0f;   // pitch rate dth (Euler, w_y cos phi - w_z sin phi), bias corrected
  float roll_rad = 0.0f;         // roll phi, left side up positive
  float gyro_bias_radps = 0.0f;  // estimated pitch-gyro (w_y) bias
  float roll_gyro_bias_radps = 0.0f;  // estimated roll-gyro (w_x) bias
  float accel_weight = 0.0f;     // 0..1, how much the accelerometer was trusted this tick
  float accel_theta_rad = 0.0f;  // the accelerometer's pitch, known acceleration removed (valid ticks)
  float accel_roll_rad = 0.0f;   // the accelerometer's roll, known acceleration removed (valid ticks)
  bool at_rest = false;          // standstill calibration gains were in use
  bool valid = false;            // false: this tick's sample was rejected or absent (held)
};

class AttitudeEstimator {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float kp_radps = 0.3f;        // rad/s, accel correction gain = crossover frequency
    float ki_radps2 = 0.0225f;    // rad/s^2, bias gain; kp^2/4 makes the loop critically damped
    float kp_roll_radps = 3.0f;   // rad/s, roll's accel correction gain (crossover), motors on
    float ki_roll_radps2 = 2.25f; // rad/s^2, roll-gyro bias gain; kp_roll^2/4, critically damped
    float kp_rest_radps = 2.0f;   // rad/s, crossover at standstill (motors off)
    float ki_rest_radps2 = 1.0f;  // rad/s^2, bias gain at standstill (critically damped)
    float accel_norm_tol_mps2 = 0.3f;  // m/s^2, | |f| - g | at which the accel weight reaches 0
    float max_error_rad = 0.1f;        // rad, clip of the accel-minus-estimate angle error
    float imu_height_m = 0.05f;        // m, sensor up the body axis from the axle
    float rest_rate_radps = 0.03f;     // rad/s, |bias-corrected gyro| below this counts as still
    float rest_norm_tol_mps2 = 0.1f;   // m/s^2, | |f| - g | below this counts as still
    float rest_dwell_s = 0.2f;         // s, stillness needed before the rest gains apply
    float rest_filter_s = 0.05f;       // s, low pass on rate and |f| excess before the rest test
    float startup_s = 1.0f;            // s, after the first sample: kp_rest (no bias learning)
    float max_bias_radps = 0.1f;       // rad/s, bias estimate clamp (BMI088 spec +-1 deg/s, x5)
    const char* validate() const;
  };

  struct Input {
    ImuSample imu;                    // this tick's sample (used only when imu.fresh)
    bool motors_off = false;          // true in STANDBY: standstill calibration is allowed
    float path_accel_mps2 = 0.0f;     // optional: axle acceleration along the path, r ddtheta_w
    float pitch_accel_radps2 = 0.0f;  // optional: ddtheta_b (for the sensor's lever arm)
    float slope_rad = 0.0f;           // optional: ground slope, the path direction
    float path_speed_mps = 0.0f;      // optional: axle speed along the path, r dtheta_w (v dpsi in a turn)
  };

  // g_mps2: the robot's gravity (RobotParams::g), what the accelerometer reads at rest.
  AttitudeEstimator(const Params& params, float g_mps2);
  void reset();
  AttitudeEstimate update(const Input& in);
  // A standstill calibration's gyro bias (body axes) replaces the integral terms' estimates
  // on x and y and is taken off w_z, clamped like them, and ends bias learning at rest until
  // reset(): the window average is the better estimate there, and the rest loop's integral
  // would fold the pitch error left at this instant into the bias (1 rad/s^2 x 7.6 mrad x
  // 0.5 s = 3.8 mrad/s at 0.02 rad/s). w_z enters the pitch rate as -w_z sin(phi): with the
  // false roll of an accelerometer y offset (0.3 m/s^2: 31 mrad) a 0.02 rad/s w_z offset
  // would drift the pitch by 0.6 mrad/s.
  void set_gyro_bias(const std::array<float, 3>& bias_radps);
  uint32_t rejected_count() const { return rejected_; }  // non-finite samples since reset

 private:
  struct AccelReading {
    float theta_rad;         // pitch the compensated specific force points to
    float roll_rad;          // roll it points to
    float norm_excess_mps2;  // | |f| - g | after compensation
    float weight;            // 0..1 trust in theta_rad and roll_rad
  };
  // The Euler rates the bias-corrected body rate means at the estimated pitch and roll.
  struct Rates {
    float pitch_radps;  // dth
    float roll_radps;   // dphi
    float yaw_radps;    // dpsi, about the vertical
  };
  // sin and cos of the estimated roll, shared by the rates and the accelerometer reading.
  struct RollTrig {
    float s, c;
  };
  RollTrig roll_trig() const;
  float pitch_rate(const ImuSample& imu, const RollTrig& roll) const;  // Rates::pitch_radps alone
  Rates euler_rates(const ImuSample& imu, const RollTrig& roll) const;
  AccelReading accel_attitude(const Input& in, const Rates& rates, const RollTrig& roll) const;

  Params params_;
  float g_mps2_;  // m/s^2, the robot's gravity
  AttitudeEstimate est_;
  float rest_time_s_ = 0.0f;
  float rest_rate_lp_ = 0.0f;    // low-passed bias-corrected rate, rad/s
  float rest_excess_lp_ = 0.0f;  // low-passed | |f| - g |, m/s^2
  float startup_left_s_ = 0.0f;
  float last_rate_radps_ = 0.0f;       // last valid pitch rate dth, rad/s
  float last_roll_rate_radps_ = 0.0f;  // last valid roll rate dphi, rad/s
  bool initialised_ = false;
  bool bias_calibrated_ = false;  // set_gyro_bias() was called since reset()
  float yaw_gyro_bias_radps_ = 0.0f;  // w_z bias from the standstill calibration (not learnt here)
  uint32_t rejected_ = 0;
};

}  // namespace twip
