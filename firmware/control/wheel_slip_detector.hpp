#pragma once
// WheelSlipDetector: the two wheels no longer roll with the body. Rolling without slip, the
// wheels' speed difference is the body's yaw rate, r (dphi_R - dphi_L) / track; a wheel that
// lifts off (unloaded on a bump's far side) or spins on a slippery patch turns at whatever
// its motor torque makes of its own small inertia, and the two rates part.
//
//   WheelSlipDetector slip{WheelSlipDetector::Params{}};  // params.validate() == nullptr
//   const bool slipping = slip.update(head.wheel_yaw_rate_radps - head.yaw_rate_radps, valid);
//
// Slipping while |wheel yaw rate - gyro yaw rate| > threshold_radps, and for hold_s after the
// last such tick: an unloaded wheel touches down and lifts again within a few ticks, and its
// speed swings back through agreement on the way. 0.15 rad/s is a 0.7 rad/s difference of
// the wheel rates (0.075 m/s at the rims); in a turn the wheel and gyro rates agree to the
// accuracy of the robot's track (a track 8 % off reads 8 % of the turn rate: 0.024 rad/s at
// 0.3 rad/s, so a turn beyond ~2 rad/s would read as slip). The ControlLoop holds the slope
// EKF and the WheelDisturbanceObserver while slipping: both read the loaded wheels' equation.

namespace twip {

class WheelSlipDetector {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float threshold_radps = 0.15f;  // rad/s, |wheel yaw rate - gyro yaw rate| that means slip
    float hold_s = 0.1f;            // s, slipping is reported this long after the last such tick

    const char* validate() const;  // nullptr or the bad field
  };

  explicit WheelSlipDetector(const Params& params) : p_(params) {}
  void reset() { hold_left_s_ = 0.0f; }
  // `valid`: both rates come from fresh, finite samples; otherwise only the hold runs down.
  bool update(float yaw_mismatch_radps, bool valid);

 private:
  Params p_;
  float hold_left_s_ = 0.0f;  // s, time the slip is still reported for
};

}  // namespace twip
