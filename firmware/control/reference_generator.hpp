#pragma once
// Path reference for the controllers: constant speed, a position move, or a remote speed
// command, each reached under speed and acceleration limits (trapezoid profiles).
//
// Usage:
//   twip::ReferenceGenerator ref{twip::ReferenceGenerator::Params{}};
//   ref.reset(measured_pos_m);               // when balancing starts
//   twip::Reference r = ref.update(command); // every tick; theta_w_ref = r.pos_m / wheel r
//
// kVelocity ramps to target_speed_mps; kPosition drives to target_pos_m cruising at
// |target_speed_mps| (max_speed_mps when it is 0) and stops there; kRemote follows
// remote_speed_mps while commands keep arriving, and ramps to 0 once the latest is older
// than remote_timeout_s. All modes share one speed state, so a mode switch is smooth.
// A run starts from reset(pos): the reference sits at the measured path position at rest,
// so the controllers see no position step, and then ramps to the commanded speed at
// max_accel_mps2. The reference is open loop (it never looks at the robot), so it holds no
// state that can wind up while the motors saturate.
// The yaw-rate reference follows target_yaw_rate_radps (kRemote: remote_yaw_rate_radps under
// the same freshness as the speed) within max_yaw_rate_radps, at max_yaw_accel_radps2.

#include "firmware/loop/command.hpp"

namespace twip {

struct Reference {
  float pos_m = 0.0f;     // path position reference
  float vel_mps = 0.0f;   // path speed reference, d(pos_m)/dt
  float acc_mps2 = 0.0f;  // path acceleration reference, d(vel_mps)/dt
  bool input_rejected = false;  // the command held a NaN/inf target: treated as "stop"
  float yaw_rate_radps = 0.0f;    // yaw-rate reference, left (CCW) positive
  float yaw_accel_radps2 = 0.0f;  // d(yaw_rate_radps)/dt
};

class ReferenceGenerator {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float max_speed_mps = 1.0f;     // m/s, |vel_ref| limit in every mode; kPosition cruise
    float max_accel_mps2 = 1.0f;    // m/s^2, |acc_ref| limit: 0 -> 0.3 m/s in 0.3 s
    float remote_timeout_s = 0.3f;  // s, a remote command older than this decays to 0
    float max_yaw_rate_radps = 2.0f;    // rad/s, |yaw-rate ref| limit (a drive frame carries <= 3)
    // rad/s^2, |d(yaw-rate ref)/dt|: 0 -> 0.5 rad/s in 0.125 s; 2.5 Nm of wheel difference
    // on the default robot, so a turn never takes more than a sliver of the balance budget.
    float max_yaw_accel_radps2 = 4.0f;

    const char* validate() const;
  };

  explicit ReferenceGenerator(const Params& params) : p_(params) {}
  void reset(float pos_m);
  Reference update(const Command& cmd);

 private:
  float speed_target(const Command& cmd, bool& rejected);
  float yaw_rate_target(const Command& cmd, bool& rejected) const;
  float position_speed(float target_pos_m, float cruise_mps) const;

  Params p_;
  Reference ref_{};
  float pos_carry_m_ = 0.0f;  // Kahan compensation: pos_m stays exact over long runs
  float remote_mps_ = 0.0f;
  float remote_yaw_radps_ = 0.0f;
  float remote_age_s_ = 0.0f;
  bool remote_valid_ = false;
};

}  // namespace twip
