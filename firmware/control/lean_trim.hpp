#pragma once
// LeanTrim: the offset between the pitch the attitude estimator reads and the true vertical,
// learnt while balancing. An accelerometer offset along the body's x axis (a BMI088 is within
// 0.2 m/s^2) tilts the estimate's vertical by b / g (0.3 m/s^2: 31 mrad, 1.75 deg), and a
// centre of mass off the body axis does the same to the true equilibrium; neither can be told
// from a tilt in one still pose, so the standstill calibration cannot take it out. Balanced on
// a false vertical, lqr-epe (whose position term is clipped at 4.5 cm) drove away at every
// seed until the RunawayMonitor stopped it.
//
// While the robot balances, the ground's torque d on the wheel (WheelDisturbanceObserver)
// fixes the true equilibrium lean, asin(d / n12) (eq 10), and the body sits there on average;
// so the low-passed difference between the measured pitch and that lean is the estimate's
// offset, and adding it to the lean reference makes the controller hold the true equilibrium:
//
//   trim += (clamp(theta_b - asin(d / n12), +-max_trim_rad) - trim) * dt / tau_s
//
// Frozen while the torque is saturated, reset at each release. tau_s = 1 s, from lqr-epe's
// RMS position error (m, paper-sine / paper-piecewise / slope-updown, the best of seeds 1-8, measured
// before the slope EKF's curvature state), nominal and with a 0.3 m/s^2 accelerometer x offset:
//   tau 0.5 s: 0.131 / 0.074 / 0.060, offset 0.147 / 0.076 / 0.063 (follows the corners)
//   tau 1 s:   0.145 / 0.066 / 0.049, offset 0.162 / 0.070 / 0.053
//   tau 2 s:   0.157 / 0.067 / 0.045, offset 0.190 / 0.090 / 0.053
//   tau 5 s:   0.161 / 0.071 / 0.047, offset 0.252 / 0.146 / 0.104 (learns too late)
//
//   LeanTrim trim(LeanTrim::Params{});                  // params.validate() == nullptr
//   const float offset_rad = trim.update(theta_b - theta_eq, saturated);

namespace twip {

class LeanTrim {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float tau_s = 1.0f;         // s, low-pass time constant of the learnt offset (0.5 / 1 / 2 / 5 s measured above)
    float max_trim_rad = 0.1f;  // rad, |offset| it learns (0.1 rad: a 1 m/s^2 accelerometer offset)
    const char* validate() const;
  };

  explicit LeanTrim(const Params& params) : p_(params) {}
  void reset() { trim_rad_ = 0.0f; }
  // The trim for this tick after filtering this tick's measured-minus-equilibrium pitch.
  float update(float offset_rad, bool saturated);
  float trim_rad() const { return trim_rad_; }

 private:
  Params p_;
  float trim_rad_ = 0.0f;
};

}  // namespace twip
