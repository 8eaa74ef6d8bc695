#pragma once
// RunawayMonitor: the supervisor's tilt limit trusts the estimated pitch, so an estimate that
// has gone wrong (a gyro offset beyond what the attitude estimator can learn) lets the robot
// balance on a false vertical and accelerate away while the log says `balance`. This monitor
// watches what a false vertical cannot hide, each for a time so that a corner's transient
// does not trip it:
//   - path speed beyond max_speed_mps (the reference never asks for more than 1 m/s);
//   - speed error |v - v_ref| beyond max_speed_error_mps: the robot no longer tracks;
//   - position error |p - p_ref| beyond max_position_error_m;
//   - the estimated pitch disagreeing with the accelerometer's (low-passed over filter_s, the
//     path acceleration already compensated) by more than max_attitude_disagreement_rad.
// The first condition held for its time trips the monitor; the caller latches FAULT (kRunaway):
// torque off, drivers idle, which is the only stop that does not rely on the failed estimate.
// One exception, the controlled stop: the first speed- or position-error trip of a run while
// the estimated pitch agrees with the accelerometer's (|disagreement| below
// hold_max_disagreement_rad) is a robot that cannot follow on a sound vertical (a slope
// steeper than its lean can climb, a blocked wheel, a push), and torque off would drop it on
// that slope. The check then says holding() instead: the caller re-anchors the reference where
// the robot stands, at rest, and ignores the drive command until a disarm; any condition that
// trips after that (the robot cannot even hold still) latches FAULT as above.
//
//   RunawayMonitor mon(RunawayMonitor::Params{});   // params.validate() == nullptr
//   mon.reset();                                    // at each release
//   const RunawayCheck c = mon.update(in);          // every tick while balancing
//   if (c.tripped()) ... FAULT;  if (c.hold_began) ... reference at rest where the robot is

#include <cstdint>

namespace twip {

enum class RunawayCause : uint8_t {
  kNone = 0,
  kSpeed = 1,          // path speed beyond max_speed_mps
  kSpeedError = 2,     // |v - v_ref| beyond max_speed_error_mps
  kPositionError = 3,  // |p - p_ref| beyond max_position_error_m
  kAttitude = 4,       // estimated pitch and accelerometer pitch disagree
};

struct RunawayCheck {
  RunawayCause cause = RunawayCause::kNone;       // the condition that tripped FAULT (kNone: none yet)
  RunawayCause hold_cause = RunawayCause::kNone;  // the tracking trip that started the hold (kNone: none)
  bool hold_began = false;                        // the hold started this tick
  float attitude_disagreement_rad = 0.0f;         // low-passed estimate minus accelerometer pitch
  bool tripped() const { return cause != RunawayCause::kNone; }
  bool holding() const { return hold_cause != RunawayCause::kNone; }
};

class RunawayMonitor {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float max_speed_mps = 1.5f;          // m/s, |path speed| (reference limit 1.0 m/s, +50 %)
    float speed_time_s = 0.5f;           // s, it must last this long
    float max_speed_error_mps = 0.8f;    // m/s, |v - v_ref| (a corner costs about 0.3 m/s)
    float speed_error_time_s = 2.0f;     // s
    float max_position_error_m = 1.5f;   // m, |p - p_ref| (a corner costs 10-15 cm)
    float position_error_time_s = 1.0f;  // s
    float max_attitude_disagreement_rad = 0.2f;  // rad, |low-passed (theta_hat - theta_accel)|
    float attitude_time_s = 1.0f;        // s
    float filter_s = 0.5f;               // s, low pass on the disagreement (body accelerations average out)
    // rad, a speed- or position-error trip with |disagreement| below this holds position instead of
    // FAULT, once per run (a stall on a sound vertical reads 1-2 mrad, a 0.05 rad/s gyro offset
    // 0.18 rad); 0 never holds; at most max_attitude_disagreement_rad
    float hold_max_disagreement_rad = 0.05f;
    const char* validate() const;
  };

  struct Input {
    float vel_mps = 0.0f;          // estimated path speed, r dtheta_w
    float vel_ref_mps = 0.0f;      // its reference
    float pos_err_m = 0.0f;        // pos - pos_ref
    float theta_b_rad = 0.0f;      // estimated pitch
    float accel_theta_rad = 0.0f;  // the accelerometer's pitch, acceleration compensated
    bool accel_valid = false;      // accel_theta_rad is this tick's (a fresh sample)
  };

  explicit RunawayMonitor(const Params& params);
  void reset();
  RunawayCheck update(const Input& in);

 private:
  static bool held(bool condition, uint32_t& ticks, uint32_t limit_ticks);

  Params p_;
  uint32_t speed_limit_ticks_;  // the Params' durations in ticks, derived once
  uint32_t speed_error_limit_ticks_;
  uint32_t position_error_limit_ticks_;
  uint32_t attitude_limit_ticks_;
  uint32_t speed_ticks_ = 0;  // consecutive ticks each condition has held
  uint32_t speed_error_ticks_ = 0;
  uint32_t position_error_ticks_ = 0;
  uint32_t attitude_ticks_ = 0;
  float disagreement_lp_rad_ = 0.0f;
  RunawayCause cause_ = RunawayCause::kNone;
  RunawayCause hold_cause_ = RunawayCause::kNone;
};

}  // namespace twip
