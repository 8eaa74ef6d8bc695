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
// The scale. A body whose n12 = m_b g l_c differs from the model's needs asin(d / n12_true),
// not asin(d / n12): a lean error proportional to the lean, which the offset alone followed one
// time constant late, as a lag (lighter or shorter body) or a lead (heavier, taller) on every
// slope change. So the equilibrium is modelled as (1 + scale) theta_eq + trim and the scale
// learnt by a normalised LMS on what the offset leaves:
//
//   e = theta_b - theta_eq - trim - scale theta_eq
//   scale += e theta_eq / (theta_eq^2 + scale_norm_rad^2) dt / scale_tau_s
//
// (slow on level ground, where the lean carries no information on the scale). Measured with the
// lean lead (lean_lead.hpp), lqr-epe RMS position error on paper-sine / piecewise / updown,
// seed 1, plant m_b x0.8: 0.167 / 0.116 / 0.064 m without the scale, 0.113 / 0.083 / 0.057 with
// scale_tau_s = 3 s (m_b x1.2 on paper-sine 0.086 -> 0.048); learning from the release on, a
// 1 s scale_tau_s fell in 8 of the 1000 sweep cases (each in its first 4 s), 3 s in 1. With
// lqr-epe's 2 s start hold (lqr_epe.hpp): 3 s gives m_b x0.8 0.146 / 0.090 / 0.055, 1.5 s
// 0.130 / 0.079 / 0.053 and no fall in the 1000 cases; the offset slowed on slopes (so the
// scale sees more of the error) was worse (m_b x0.6 fell on paper-sine).
//
//   LeanTrim trim(LeanTrim::Params{});                  // params.validate() == nullptr
//   const float scale = trim.scale();                   // this tick's lean is (1 + scale) theta_eq
//   const float offset_rad = trim.update(theta_b, theta_eq, saturated, learn_scale);

namespace twip {

class LeanTrim {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float tau_s = 1.0f;         // s, low-pass time constant of the learnt offset (0.5 / 1 / 2 / 5 s measured above)
    float max_trim_rad = 0.1f;  // rad, |offset| it learns (0.1 rad: a 1 m/s^2 accelerometer offset)
    float scale_tau_s = 1.5f;   // s, time constant of the scale's learning at leans above scale_norm_rad
    float scale_norm_rad = 0.05f;  // rad, lean below which the scale learns slower (level ground)
    float min_scale = -0.5f;    // -, the body's n12 up to 2x the model's
    float max_scale = 0.5f;     // -, down to 1 / 1.5 of it
    const char* validate() const;
  };

  explicit LeanTrim(const Params& params) : p_(params) {}
  void reset() { trim_rad_ = scale_ = 0.0f; }
  // The offset for this tick after filtering this tick's measured pitch `theta_b_rad` against
  // the model's equilibrium `theta_eq_rad` (with the scale of the tick before); the scale then
  // learns if `learn_scale`. Saturated torque or a non-finite input holds both.
  float update(float theta_b_rad, float theta_eq_rad, bool saturated, bool learn_scale);
  float trim_rad() const { return trim_rad_; }
  float scale() const { return scale_; }

 private:
  Params p_;
  float trim_rad_ = 0.0f;
  float scale_ = 0.0f;  // -, the equilibrium is (1 + scale) theta_eq + trim
};

}  // namespace twip
