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
//   theta_b_ref = asin(d / n12) + trim                     equilibrium lean, eq (10) with d,
//                                                          plus LeanTrim (lean_trim.hpp)
//   e_p = clamp(pos_ref - r theta_w, +-position_error_limit_m)
//   tau = d + k1 (th_b - th_b_ref) + k2 dth_b - k_p k3 e_p / r + k4 (dth_w - v_ref / r)
// i.e. the slope torque fed forward, the body leaned for it, and the LQR gains (lqr_gains.hpp)
// as the feedback around that equilibrium. What each part buys (measured, out/report.md):
// - d from a 55 ms momentum observer instead of the EKF: after a corner the EKF needs five
//   gated windows to re-acquire, and a stale slope feed-forward pushes the robot off a crest.
// - the feedback of LQR rather than the sliding surface: with c = [15, 6, 0.5] the surface's
//   zero dynamics have a 0.56 1/s pole (1.8 s position recovery), and a surface with fast
//   zero dynamics (c2 near 5) is singular near upright; inside its boundary layer an SMC is
//   a linear state feedback anyway, and LQR's is the better-damped one.
// - a softer, clipped position term (k_p = 0.8, 4.5 cm): a corner costs every controller
//   10-15 cm of path; recovering it at full stiffness spends more velocity error than LQR
//   spends by never recovering it (LQR keeps the deficit as its slope offset).
// - the lean trim: with the position term bounded, a false vertical (an accelerometer x
//   offset of 0.3 m/s^2) drove the robot away at every seed; the trim learns that lean.

#include <array>

#include "firmware/control/controller_io.hpp"
#include "firmware/control/lean_trim.hpp"
#include "firmware/control/lqr_gains.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

class LqrEpe {
 public:
  struct Params {
    // N m/rad, N m s/rad, N m/rad, N m s/rad: feedback on [th_b, dth_b, th_w, dth_w] errors
    std::array<float, 4> gain = lqr_gains::kGain;
    float position_gain_scale = 0.8f;     // -, k_p: the position gain is k_p * gain[2]
    float position_error_limit_m = 0.045f;  // m, |e_p| clip: bounds the catch-up speed
    float lean_max_rad = 0.6f;            // rad, |theta_b_ref| clamp (34 deg)
    LeanTrim::Params trim{};              // the learnt lean offset (IMU x offset, centre of mass)

    // nullptr, or "robot", or the first bad field ("gain": the feedback with k_p does not
    // stabilise `robot`).
    const char* validate(const RobotParams& robot) const;
  };

  LqrEpe(const RobotParams& robot, const Params& params);
  void reset() { trim_.reset(); }  // at each release; the observer belongs to the ControlLoop
  ControllerOutput update(const ControllerInput& in);
  float trim_rad() const { return trim_.trim_rad(); }

 private:
  Params p_;
  float r_m_;  // m, wheel radius
  float n12_;
  LeanTrim trim_;
};

}  // namespace twip
