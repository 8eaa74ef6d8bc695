#pragma once
// The sliding surface of eq (17), s = c1 th_b + c2 dth_b + c3 th_w + dth_w (errors from the
// reference), against the robot it steers: its zero dynamics, its c.g-hat singularity, and
// the surface that gives a robot the paper's sliding dynamics.
//
// Usage:
//   const twip::SurfaceGains c = twip::surface_for_robot(robot);  // the paper's dynamics on s = 0
//   const twip::SurfaceCheck k = twip::check_surface(robot, c);
//   if (const char* field = twip::surface_fault(k, c, min_singular_tilt_rad)) ...  // "c1".."c3"
//
// On the upright linearisation (twip_model.hpp, UprightLinearT) with s held at 0, the motion
// left is the zeros of s(p) / tau(p): p^3 + d2 p^2 + d1 p + d0 with k = c2 g1 + g2 (c g-hat
// upright) and
//   d2 = (c1 g1 + c3 g2) / k,   d1 = -n12 / (Mbar k),   d0 = c3 d1.
// So the zero dynamics need k < 0, i.e. c2 > c2* = (m11 + m12) / (m22 + m12), the same c2 at
// which eq (18) is singular upright, and (Hurwitz) c3 > 0 and d2 > c3, i.e.
// c1 > c3 (g2 - k) / (-g1). c2* moves with the robot: 4.996 for the paper's, 6.304 for a
// body 40 % lighter (c2 = 6 then has a zero-dynamics pole at +43 1/s), 5.976 for I_b x1.4
// (c2 = 6 leaves |k| = 0.016 and a pole at -489 1/s). The damping c_w is matched and moves
// none of this. Given (d2, d1, d0) the surface is unique: k = -n12 / (Mbar d1), c3 = d0 / d1,
// c2 = (k - g2) / g1, c1 = (k d2 - c3 g2) / g1. The paper's c = [15, 6, 0.5] on the paper's
// robot gives d = (12.452, 61.790, 30.895): poles -5.946 +- 4.447i, -0.560 1/s.

#include "firmware/model/robot_params.hpp"

namespace twip {

struct SurfaceGains {
  float c1 = 15.0f;  // 1/s, pitch-error weight of s (paper Sec IV)
  float c2 = 6.0f;   // -, pitch-rate weight of s (paper Sec IV)
  float c3 = 0.5f;   // 1/s, wheel-angle-error weight of s (paper Sec IV)
};

// p^3 + d2 p^2 + d1 p + d0: the characteristic polynomial of the motion on s = 0.
struct ZeroDynamics {
  double d2;  // 1/s
  double d1;  // 1/s^2
  double d0;  // 1/s^3
};

struct SurfaceCheck {
  float c2_singular;        // -, (m11 + m12) / (m22 + m12): c g-hat = 0 upright; c2 must exceed it
  float c1_min;             // 1/s, c3 (g2 - k) / (-g1): below it the zero dynamics are unstable
  float cg_upright;         // rad/s^2 per N m, c g-hat at upright (k; negative when c2 > c2*)
  float singular_tilt_rad;  // rad, |th_b + alpha| where c g-hat changes sign (pi/2: not within 90 deg)
  ZeroDynamics zero;        // the motion on s = 0 (meaningful when cg_upright != 0)
};

// The zero dynamics of the paper's surface c = [15, 6, 0.5] on the paper's robot.
ZeroDynamics paper_zero_dynamics();

// The surface with the given zero dynamics on `robot` (the paper's c for the paper's robot).
SurfaceGains surface_for_robot(const RobotParams& robot, const ZeroDynamics& target = paper_zero_dynamics());

SurfaceCheck check_surface(const RobotParams& robot, const SurfaceGains& c);

// nullptr when the zero dynamics are stable and c g-hat keeps its upright sign out to
// min_singular_tilt_rad, else the field to change: "c2" (c2 <= c2_singular, or singular
// inside the tilt margin), "c3" (<= 0), "c1" (<= c1_min).
const char* surface_fault(const SurfaceCheck& check, const SurfaceGains& c, float min_singular_tilt_rad);

}  // namespace twip
