#pragma once
// LeanLead: asks the body to lean ahead of a lean that keeps changing, by the lag with which
// the balance loop follows its lean reference. On continuous uneven ground the equilibrium lean
// asin(d / n12) (eq 10) moves with the slope under the wheel; lqr-epe's body reached it about
// 0.15 s late and the robot paid for the lag in position (a lean short of the equilibrium is
// answered by a speed error, k1 / k4 = 32 rad/s of wheel rate per rad). The lead is the
// equilibrium's rate times lead_s, taken through two filter_s lags so the observer's rate noise
// is not differentiated, and clamped: a corner of the ground steps the equilibrium, which no
// lead can anticipate, and an unclamped lead turned that step into a kick.
//
//   lead = clamp(lead_s s / (1 + filter_s s)^2 theta_eq, +-max_lead_rad)
//
// lqr-epe's RMS position error (m, paper-sine / paper-piecewise / slope-updown, seed 1, before the
// lean scale and the 2 s start hold) against lead_s, filter_s 0.05 s, clamp 0.03 rad:
//   no lead 0.145 / 0.066 / 0.049;  0.15 s 0.053 / 0.052 / 0.039;  0.2 s 0.047 / 0.055 / 0.040
// and the torque's total variation rose 1-3 % (442 -> 451 N m/s on paper-sine); a one-lag
// filter (lead_s 0.2, gain 1 / 0.2 s) gave 0.046 / 0.039 / 0.037 but +66 % total variation.
//
//   LeanLead lead(LeanLead::Params{});              // params.validate() == nullptr
//   const float lead_rad = lead.update(theta_eq, hold);  // hold: 0, the filter follows

namespace twip {

class LeanLead {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float lead_s = 0.15f;        // s, how far ahead of the equilibrium the reference leans
    float filter_s = 0.05f;      // s, each of the two lags the equilibrium's rate is taken through
    float max_lead_rad = 0.03f;  // rad, |lead| (1.7 deg): a corner's step is not anticipated
    const char* validate() const;  // nullptr or the bad field
  };

  explicit LeanLead(const Params& params) : p_(params), gain_(params.lead_s / params.filter_s) {}
  void reset() { lag1_ = lag2_ = 0.0f; }
  // The lead for this tick of the equilibrium `theta_rad`; 0 while `hold`, the filter then
  // following theta so the lead starts from 0 when the hold ends. A non-finite theta holds too.
  float update(float theta_rad, bool hold);

 private:
  Params p_;
  float gain_;         // 1, lead_s / filter_s
  float lag1_ = 0.0f;  // rad, theta through one filter_s lag
  float lag2_ = 0.0f;  // rad, through two
};

}  // namespace twip
