#pragma once
// LeanLead: asks the body to lean ahead of a lean that keeps changing. On continuous uneven
// ground the equilibrium lean asin(d / n12) (eq 10) moves with the slope under the wheel, and
// lqr-epe's body follows its lean reference with a lag; every lean short of the equilibrium is
// answered by a speed error (k1 / k4 = 32 rad/s of wheel rate per rad), which the robot pays in
// position. The lead is the equilibrium's rate times lead_s, taken through two filter_s lags so
// the observer's rate noise is not differentiated, and clamped: a corner of the ground steps the
// equilibrium, which no lead can anticipate, and an unclamped lead turned that step into a kick.
//
//   lead = clamp(lead_s s / (1 + filter_s s)^2 theta_eq, +-max_lead_rad)
//
// lqr-epe's RMS position error (m, paper-sine / paper-piecewise / slope-updown, seed 1, before the
// lean scale; filter_s 0.05 s):
//   no lead                                          0.145 / 0.066 / 0.049
//   lead_s 0.15 s, clamp 0.03 rad, from 0.3 s        0.053 / 0.052 / 0.039  (torque TV 442 -> 451 N m/s)
//   lead_s 0.2 s, clamp 0.04 rad, from the release   0.045 / 0.048 / 0.037  (one fall in 200 sweep cases)
//   lead_s 0.2 s, unclamped                          0.044 / 0.038 / 0.034  (fell at a piecewise corner
//                                                                            with plant l_c x1.2 or a payload)
// and a one-lag lead (gain 1 over a 0.2 s lag) gave 0.046 / 0.039 / 0.037 at +66 % torque TV.
//
// The lead is a derivative of the observer's d_hat, which on a body lighter than the model also
// answers the wheel's acceleration: fed back through the lean, that rings the loop at 2.6-2.8 Hz
// (plant m_b x0.6; slower lags only moved the ringing to 2.1-2.2 Hz on the slopes). So the lead
// is multiplied by the authority of a SpeedRing (speed_ring.hpp) on the speed error, which stays
// 1 on ground-driven speed errors and falls towards 0 while the loop rings.
//
//   LeanLead lead(LeanLead::Params{});                        // params.validate() == nullptr
//   const float lead_rad = lead.update(theta_eq, v_err, hold);  // hold: 0, the filters follow

#include "firmware/control/speed_ring.hpp"

namespace twip {

class LeanLead {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float lead_s = 0.15f;        // s, how far ahead of the equilibrium the reference leans
    float filter_s = 0.05f;      // s, each of the two lags the equilibrium's rate is taken through
    float max_lead_rad = 0.03f;  // rad, |lead| (1.7 deg): a corner's step is not anticipated
    SpeedRing::Params ring{};    // the lead's authority against the loop's own ringing (its dt_s = dt_s)
    const char* validate() const;  // nullptr or the bad field ("ring" for ring's, or its dt_s)
  };

  explicit LeanLead(const Params& params) : p_(params), gain_(params.lead_s / params.filter_s), ring_(params.ring) {}
  void reset() {
    lag1_ = lag2_ = 0.0f;
    ring_.reset();
  }
  // The lead for this tick of the equilibrium `theta_rad` and the speed error (m/s); 0 while
  // `hold`, the filters then following so the lead starts from 0 when the hold ends. A
  // non-finite theta gives 0 (the ring keeps its state).
  float update(float theta_rad, float speed_error_mps, bool hold);
  float authority() const { return ring_.authority(); }  // the ring's, this tick: 0..1

 private:
  Params p_;
  float gain_;         // 1, lead_s / filter_s
  SpeedRing ring_;
  float lag1_ = 0.0f;  // rad, theta through one filter_s lag
  float lag2_ = 0.0f;  // rad, through two
};

}  // namespace twip
