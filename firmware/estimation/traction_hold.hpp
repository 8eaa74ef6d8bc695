#pragma once
// TractionHold: the wheel motion the controllers see while a wheel slips. A wheel off the
// ground (a bump's far side) or spinning on a slippery patch turns at whatever its motor torque
// makes of its own small inertia, so the wheels' mean rate reads a ground speed the body does not
// have; a state feedback on it (LQR's k4 (dth_w - v_ref / r), 4.8 N m per rad/s of the wheel)
// answers with more torque on the same wheel, which spins it further. On MuJoCo's 3 cm bump
// under the left wheel at 0.55 m/s that loop took lqr-epe's mean wheel speed from 0.9 to
// 11 m/s within 0.15 s at the motors' limit, and it fell at all 8 seeds.
//
// Once the wheels' yaw rate parts from the gyro's by more than engage_radps, and for as long
// as the WheelSlipDetector then reports the slip, the rate given on is the one of the last tick
// before (the ground speed the body had), and the angle advances by that rate; what the spinning
// wheels turned beyond it stays an offset after the slip ends (the robot did not travel it):
//
//   offset += (dth_w - held) dt   while held, else held = dth_w
//   theta_w = odometry theta_w - offset,  dtheta_w = holding ? held : odometry dtheta_w
//
// The detector's own 0.15 rad/s, which holds the slope EKF and the disturbance observer, is
// too low to take the speed feedback away: on MuJoCo's turn-sine (0.5 rad/s on the 34 deg
// sine) lqr's 21 deg of tilt parts the two rates by up to 0.17 rad/s, and holding its wheel rate
// there made it fall at 15.9 s; an unloaded wheel on the bump parts them by 0.4-1.0 rad/s.
//
//   TractionHold traction(TractionHold::Params{});  // params.validate() == nullptr
//   traction.reset();                                // at each release: offset 0
//   const TractionHold::Wheel w =
//       traction.update(odometry.theta_w_rad, odometry.dtheta_w_radps, slipping, wheel_rate - gyro_rate);

#include <cmath>

namespace twip {

class TractionHold {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float engage_radps = 0.4f;  // rad/s, |wheel yaw rate - gyro yaw rate| that starts a hold
    const char* validate() const;  // nullptr or the bad field
  };
  struct Wheel {
    float theta_w_rad = 0.0f;     // absolute wheel angle less the slip's offset
    float dtheta_w_radps = 0.0f;  // absolute wheel rate, held while slipping
  };

  explicit TractionHold(const Params& params) : p_(params) {}
  void reset() {
    held_radps_ = 0.0f;
    offset_rad_ = 0.0f;
    primed_ = false;
    holding_ = false;
  }
  // `slipping`: the WheelSlipDetector's report; `mismatch_radps`: wheel yaw rate - gyro yaw rate
  // (0 when either is invalid). A non-finite rate is passed on unheld and leaves the hold as it was.
  Wheel update(float theta_w_rad, float dtheta_w_radps, bool slipping, float mismatch_radps);
  bool holding() const { return holding_; }
  float offset_rad() const { return offset_rad_; }  // rad, the angle the slips added

 private:
  Params p_;
  float held_radps_ = 0.0f;  // rad/s, the rate of the last tick before the hold
  float offset_rad_ = 0.0f;  // rad
  bool primed_ = false;      // a tick without a hold has set held_radps_ since the reset
  bool holding_ = false;
};

inline TractionHold::Wheel TractionHold::update(float theta_w_rad, float dtheta_w_radps, bool slipping,
                                                float mismatch_radps) {
  if (!std::isfinite(dtheta_w_radps)) return Wheel{theta_w_rad - offset_rad_, dtheta_w_radps};
  // Starts past engage_radps, lasts while the detector reports the slip (whose rates swing back
  // through agreement on the way). A slip before any rolling tick since the reset has no ground
  // speed to hold.
  holding_ = slipping && primed_ && (holding_ || std::fabs(mismatch_radps) > p_.engage_radps);
  if (!holding_) {
    held_radps_ = dtheta_w_radps;
    primed_ = true;
    return Wheel{theta_w_rad - offset_rad_, dtheta_w_radps};
  }
  offset_rad_ += (dtheta_w_radps - held_radps_) * p_.dt_s;
  return Wheel{theta_w_rad - offset_rad_, held_radps_};
}

}  // namespace twip
