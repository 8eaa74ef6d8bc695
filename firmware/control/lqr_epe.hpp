#pragma once
// lqr-epe: LQR state feedback around the equilibrium the paper's EPE idea gives (lean to the
// equilibrium of the slope, eq 10/27), the slope torque taken from a wheel disturbance
// observer and fed forward, with a learnt lean trim: what the issue 4 study found the paper's
// idea needs on our plant. Not a sliding-mode law (it was called smc-epe-plus before).
//
// Usage:
//   twip::LqrEpe lqr_epe{robot, twip::LqrEpe::Params{}};  // robot: n12 (the lean), r (the path)
//   twip::ControllerOutput out = lqr_epe.update(input);  // input.wheel_disturbance_nm from
//                                                        // the WheelDisturbanceObserver
//
// Law, with d = input.wheel_disturbance_nm (n22 sin(alpha) on steady ground):
//   theta_eq = asin(d / n12)                               equilibrium lean, eq (10) with d
//   theta_b_ref = (1 + scale) theta_eq + lead + trim       LeanTrim's scale and offset
//                                                          (lean_trim.hpp), LeanLead's lead of
//                                                          the scaled lean (lean_lead.hpp)
//   e_p = clamp(pos_ref - r theta_w, +-e_max), e_max from position_error_limit_m (0.5 m) on
//       ground up to position_full_slope_rad (by the slope torque d / n22) down to
//       position_error_steep_m (4.5 cm) from position_steep_slope_rad on
//   w = 1 / (1 + (max(|dth_w r - v_ref| - trust_speed_error_mps, 0) / trust_width_mps)^2),
//       except w = 1 while short of lean: scale > trust_lean_scale_min, the speed error of the
//       other sign than the lean and |speed error| <= trust_signed_max_mps
//   lead weighted by 1 / (1 + (max(m - one_wheel_deadband_radps, 0) / one_wheel_width_radps)^2),
//       m the held |wheel yaw rate - gyro yaw rate|: a slope change one wheel meets alone
//   tau = w d + k1 (th_b - w th_b_ref) + k2 dth_b - k_p k3 e_p / r + k4 (dth_w - v_ref / r)
// i.e. the slope torque fed forward, the body leaned for it, and the LQR gains (lqr_gains.hpp)
// as the feedback around that equilibrium; w, the trust in that equilibrium, takes the law
// towards plain LQR while the robot is far off its reference speed. What each part buys
// (measured, out/report.md):
// - d from a 55 ms momentum observer instead of the EKF: after a corner the EKF needs five
//   gated windows to re-acquire, and a stale slope feed-forward pushes the robot off a crest.
// - the feedback of LQR rather than the sliding surface: with c = [15, 6, 0.5] the surface's
//   zero dynamics have a 0.56 1/s pole (1.8 s position recovery), and a surface with fast
//   zero dynamics (c2 near 5) is singular near upright; inside its boundary layer an SMC is
//   a linear state feedback anyway, and LQR's is the better-damped one.
// - a softer position term (k_p = 0.5), clipped at 0.5 m and, on steep ground, at 4.5 cm (below).
//   A corner costs every controller 10-15 cm of path; recovering it at full stiffness spends more
//   velocity error than LQR spends by never recovering it (LQR keeps the deficit as its slope
//   offset). Until the sixth session of 2026-12-22 the clip was 4.5 cm everywhere (k_p 0.8).
// - the lean trim: with the position term bounded, a false vertical (an accelerometer x
//   offset of 0.3 m/s^2) drove the robot away at every seed; the trim learns that lean.
// - the lean lead and the lean scale (from 2026-12-22): RMS position error, seeds 1-8, paper-sine
//   / piecewise / updown 0.145 / 0.066 / 0.049 -> 0.090 / 0.056 / 0.040 m; the 1000-case sweep's
//   p95 0.172 -> 0.095 m (seed 1); with the scale from LeanScaleFit (later that day) 0.081 /
//   0.052 / 0.041 m and p95 0.088 m. Both act only adapt_after_s after a release: with the lead from
//   0.3 s, two heavier-than-model bodies released beside a steep valley fell at 2.8 and 3.9 s
//   (sweep seed 1, cases 239 and 351), and a lead on the observer's first 55 ms (d_hat rising
//   from 0 to the slope's torque) kicked a robot released on a 30 deg slope over.
// - the trust w and the hold's lean clamp (2026-12-22, third session): without them 22 of the
//   8000 cases of the sweep at seeds 1-8 failed, every one a heavier-than-model body on a steep
//   harmonic ground, released beside a 13-31 deg slope (the model's lean, up to x1.7 of what the
//   body needs, went past what 38 N m can catch) or rolled back into a valley and shot over the
//   next crest (the velocity term's lean-in overshot, then saturated braking); with them none
//   fails, at the price of 0.081 -> 0.084 m on paper-sine and 0.052 -> 0.057 m on piecewise,
//   whose corners are speed-error transients (README, "Robustness sweep").
// - the scale learning from 1 s after a release instead of 2 s (scale_after_s; fourth session of
//   2026-12-22): paper-sine, released on a 19 deg descent, runs ahead during the start hold and
//   spends the rest of the run recovering it (62 % of its squared error was in 2-4 s); a scale
//   learnt a second earlier leans the body right sooner: seed 1 0.0835 -> 0.0730 m on
//   paper-sine, l_c x0.8 0.141 -> 0.138, m_b x0.8 0.105 -> 0.099, accelerometer x +0.3
//   0.136 -> 0.127. From 0.5 s one heavier body with a payload (sweep seed 2, case 930)
//   overspeeds over a crest and falls at 5.8 s; from 1 s the sweep has no failure at seeds 1-8.
// - the trust kept whole for a body short of lean (fifth session of 2026-12-22): the trust takes
//   lean away from every body far off its speed, but a body the scale fit found lighter or
//   shorter than the model (scale > 0.05) that runs behind on a climb or ahead on a descent is
//   off its speed because it leans too little, and less lean made it worse. lqr-epe, seeds 1-2,
//   sine / piecewise / updown against the nominal body (whose figures move by 0.0002 m at most):
//   m_b x0.8 x1.35 / x1.34 / x1.25 -> x1.34 / x1.26 / x1.20, l_c x0.8 x1.87 / x1.54 / x1.39 ->
//   x1.86 / x1.38 / x1.34 (seeds 1-8, README: x1.35 / x1.25 / x1.21 and x1.87 / x1.38 / x1.35).
//   Not for any body (the sign alone: 5 sweep falls at seeds 2-3), not in the start hold (scale
//   still 0), and not past 0.8 m/s: sweep seed 2 case 148 (m_b x1.13, l_c x0.83) crests a 31 deg
//   hump at 1.35 m/s, where the whole lean-back over-rotated the body (-0.6 rad, 82 N m asked)
//   and it fell at 4.6 s.
// - the lead kept from a slope one wheel meets alone (fifth session of 2026-12-22): on MuJoCo's
//   3 cm bump under the left wheel (sim_host/scenarios/3d/bump.toml) at 0.4 m/s lqr-epe fell at 7
//   of 8 seeds, at 0.45 at 8 (lqr and smc-epe stood): on the climb the observer reads a slope and
//   the body leans +0.07 rad for it, at the crest the lead takes the reference to 0 while the body
//   still leans, the law drives the wheels under it to 0.9-1.2 m/s and a wheel leaves the ground.
//   A bump under one wheel parts the wheels' yaw rate from the gyro's (the planar studies read
//   under 0.03 rad/s nearly always); with the lead weighted down by that, none falls at 0.3-0.45
//   m/s and 3 of 8 at 0.5 as before (0.6: 8 of 8 either way); the planar studies move by at most
//   1e-5 m (seeds 1-8; bit for bit at 7 of them) and 21 of the 1000 sweep runs at seed 1 by at
//   most 2e-5 m, the sweep's counts and percentiles the same.
// - the position clip widened to 0.5 m with k_p 0.8 -> 0.5, narrowed back to 4.5 cm on steep
//   ground (sixth session of 2026-12-22): the 4.5 cm clip let the position term push back with
//   at most 1.8 N m, so a robot released on paper-sine's 19 deg descent, 0.35-0.48 m ahead after
//   the start hold, crept back for seconds, and an unlearnt lean offset above ~12 mrad won over it
//   (README, "IMU offsets"). Widened everywhere (k_p 0.5), 1-4 sweep falls per seed at seeds 1-4,
//   each a heavier body held at the torque limit on a 30-34 deg descent that the position term
//   asked to brake harder; narrowed from the slope torque of 18 deg (position_full_slope_rad)
//   to 4.5 cm at 27.5 deg (position_steep_slope_rad), none. Seeds 1-8, sine / piecewise / updown:
//   nominal 0.073-0.074 / 0.057-0.058 / 0.042 -> 0.056-0.057 / 0.052 / 0.042-0.043 m (RMS speed
//   error at seed 1 0.063 / 0.093 / 0.093 -> 0.069 / 0.103 / 0.095 m/s); m_b x0.8 x1.35 / x1.25 /
//   x1.21 -> x1.16-1.18 / x1.12 / x1.14-1.19 of that nominal; accelerometer x +0.3 m/s^2 x1.73 /
//   x1.09 / x1.12 -> x1.26-1.30 / x1.06 / x1.09-1.12; sweep p95 at seeds 1-8 0.079-0.102 ->
//   0.071-0.086 m, no failure.

#include <array>
#include <cstdint>

#include "firmware/control/controller_io.hpp"
#include "firmware/control/lean_lead.hpp"
#include "firmware/control/lean_trim.hpp"
#include "firmware/control/lqr_gains.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

class LqrEpe {
 public:
  struct Params {
    // N m/rad, N m s/rad, N m/rad, N m s/rad: feedback on [th_b, dth_b, th_w, dth_w] errors
    std::array<float, 4> gain = lqr_gains::kGain;
    float position_gain_scale = 0.5f;     // -, k_p: the position gain is k_p * gain[2]
    float position_error_limit_m = 0.5f;  // m, |e_p| clip where the ground leaves torque for it: bounds the catch-up speed
    float position_error_steep_m = 0.045f;  // m, |e_p| clip on steep ground, where the slope takes the torque
    float position_full_slope_rad = 0.32f;   // rad, slope asin(d / n22) up to which the clip is position_error_limit_m
    float position_steep_slope_rad = 0.48f;  // rad, slope from which it is position_error_steep_m (linear in sin between)
    float lean_max_rad = 0.6f;            // rad, |theta_b_ref| clamp (34 deg)
    LeanTrim::Params trim{};              // the learnt lean offset (IMU x offset, centre of mass) and scale
    LeanLead::Params lead{};              // the lean ahead of a changing equilibrium (its dt_s = trim's)
    float adapt_after_s = 2.0f;           // s after a release before the lead acts (the start hold)
    float scale_after_s = 1.0f;           // s after a release before the lean scale learns (<= adapt_after_s)
    float hold_lean_max_rad = 0.2f;       // rad, |theta_eq| clamp during those adapt_after_s (x1.7 bodies)
    float trust_speed_error_mps = 0.2f;   // m/s, |speed error| up to which the equilibrium is trusted (w = 1)
    float trust_width_mps = 0.5f;         // m/s, speed error beyond that which halves w
    float trust_lean_scale_min = 0.05f;   // -, learnt scale above which a body short of lean keeps w = 1
    float trust_signed_max_mps = 0.8f;    // m/s, |speed error| beyond which w acts whatever its sign
    // The lead's weight 1 / (1 + (max(m - one_wheel_deadband_radps, 0) / one_wheel_width_radps)^2),
    // m = |wheel yaw rate - gyro yaw rate| held at its peak and decaying over one_wheel_decay_s:
    float one_wheel_deadband_radps = 0.03f;  // rad/s, what both wheels on one ground read (noise, a turn's track error)
    float one_wheel_width_radps = 0.05f;     // rad/s, beyond the dead band: halves the lead
    float one_wheel_decay_s = 0.3f;          // s, how long a peak keeps the lead down (a bump's crest and far side)

    // The update period of the trim, its scale fit and the lead, which must be one.
    void set_dt_s(float dt_s) { trim.dt_s = trim.fit.dt_s = lead.dt_s = lead.ring.dt_s = dt_s; }

    // nullptr, or "robot", or the first bad field ("gain": the feedback with k_p does not
    // stabilise `robot`; "lead" also when its dt_s is not the trim's).
    const char* validate(const RobotParams& robot) const;
  };

  LqrEpe(const RobotParams& robot, const Params& params);
  // At each release; the observer belongs to the ControlLoop.
  void reset() {
    trim_.reset();
    lead_.reset();
    ticks_ = 0;
    trust_ = 1.0f;
    one_wheel_radps_ = 0.0f;
  }
  ControllerOutput update(const ControllerInput& in);
  float trim_rad() const { return trim_.trim_rad(); }
  float lean_scale() const { return trim_.scale(); }
  float trust() const { return trust_; }  // w of the latest update, 0..1

 private:
  Params p_;
  float r_m_;  // m, wheel radius
  float n12_;
  float inv_n22_;             // 1 / n22: d / n22 is the sine of the slope d means
  float s_full_;              // sin(position_full_slope_rad)
  float inv_steep_width_;     // 1 / (sin(position_steep_slope_rad) - s_full_)
  float position_clip_span_;  // position_error_limit_m - position_error_steep_m
  float s_max_;       // sin(lean_max_rad)
  float s_hold_max_;  // sin(min(hold_lean_max_rad, lean_max_rad))
  float trust_ = 1.0f;
  float one_wheel_radps_ = 0.0f;  // held |wheel yaw rate - gyro yaw rate|
  float one_wheel_decay_;         // dt / one_wheel_decay_s
  float inv_one_wheel_width_;     // 1 / one_wheel_width_radps
  LeanTrim trim_;
  LeanLead lead_;
  uint32_t adapt_ticks_;  // adapt_after_s in ticks
  uint32_t scale_ticks_;  // scale_after_s in ticks
  uint32_t ticks_ = 0;    // since the release, counted up to adapt_ticks_ + 1
};

}  // namespace twip
