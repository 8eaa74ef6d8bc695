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
// slope change. So the equilibrium is modelled as (1 + scale) theta_eq + trim, the scale taken
// from a two-state fit of offset and scale (LeanScaleFit, weighted to near-static ticks) and the
// trim low-passing what the scale leaves:
//
//   trim += (clamp(theta_b - (1 + scale) theta_eq, +-max_trim_rad) - trim) * dt / tau_s
//
// The fit's own offset is a nuisance state that keeps its scale unbiased; the trim, faster, also
// carries what no static fit explains (a lag, a release). lqr-epe RMS position error (m,
// paper-sine / piecewise / updown, seed 1; plant m_b x0.8, l_c x0.8, accelerometer x +0.3 m/s^2):
//   no scale                                      0.167 / 0.116 / 0.064 (m_b x0.8)
//   normalised LMS on what the 1 s trim leaves,
//   1.5 s (until 2026-12-22)                      nominal 0.090 / 0.056 / 0.040, m_b x0.8 0.130 /
//                                                 0.079 / 0.053, l_c x0.8 0.165 / 0.088 / 0.060,
//                                                 accel 0.131 / 0.059 / 0.045
//   LeanScaleFit                                  nominal 0.081 / 0.052 / 0.041, m_b x0.8 0.103 /
//                                                 0.068 / 0.049, l_c x0.8 0.127 / 0.077 / 0.055,
//                                                 accel 0.122 / 0.056 / 0.046
// The LMS took the 1 s offset's share of each slope change (the trim, lagging an earlier slope,
// drove the scale negative while the lean returned to level: -0.11 at 5 s on paper-sine for a
// body wanting +0.3) and settled short of the body's scale.
//
//   LeanTrim trim(LeanTrim::Params{});                  // params.validate() == nullptr
//   const float scale = trim.scale();                   // this tick's lean is (1 + scale) theta_eq
//   const float offset_rad = trim.update(theta_b, theta_eq, dtheta_b, speed_error, saturated, learn_scale);

#include "firmware/control/lean_scale_fit.hpp"

namespace twip {

class LeanTrim {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float tau_s = 1.0f;         // s, low-pass time constant of the learnt offset (0.5 / 1 / 2 / 5 s measured above)
    float max_trim_rad = 0.1f;  // rad, |offset| it learns (0.1 rad: a 1 m/s^2 accelerometer offset)
    LeanScaleFit::Params fit;   // the scale's fit; its dt_s must be dt_s
    const char* validate() const;
  };

  explicit LeanTrim(const Params& params) : p_(params), fit_(params.fit) {}
  void reset() {
    trim_rad_ = 0.0f;
    fit_.reset();
  }
  // The offset for this tick: the scale's fit takes this tick's measured pitch `theta_b_rad`,
  // the model's equilibrium `theta_eq_rad`, the pitch rate and the speed error (m/s, measured -
  // reference; learning the scale only if `learn_scale`), then the trim filters what the new
  // scale leaves. Saturated torque or a non-finite input holds both.
  float update(float theta_b_rad, float theta_eq_rad, float dtheta_b_radps, float speed_error_mps, bool saturated,
               bool learn_scale);
  float trim_rad() const { return trim_rad_; }
  float scale() const { return fit_.scale(); }  // -, the equilibrium is (1 + scale) theta_eq + trim

 private:
  Params p_;
  LeanScaleFit fit_;
  float trim_rad_ = 0.0f;
};

}  // namespace twip
