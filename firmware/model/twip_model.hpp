#pragma once
// The planar TWIP dynamics of eq (1)-(2) solved for the accelerations, in the paper's
// control-affine form eq (3)-(9), (14)-(15): ddtheta_b = f1 + g1 u, ddtheta_w = f2 + g2 u.
// This is the ONE place the firmware holds the model (controllers, estimators).
//
// Usage:
//   const auto m = twip::InertiaTerms::from(params);
//   const auto d = twip::twip_affine(m, params.c_w, theta_b, dtheta_b, dtheta_w, alpha);
//   float ddtheta_b = d.f1 + d.g1 * tau;
//
// Signs (DESIGN.md section 3, re-derived by Lagrange): u = tau is the planar motor torque,
// positive drives the wheel forward, the body gets -tau; the damping c_w acts on the
// relative rate phi_dot = dtheta_w - dtheta_b with the same lever, so it enters exactly
// as tau - c_w phi_dot. With c = cos(theta_b + alpha), s = sin(theta_b + alpha):
//   body:  m11 ddth_b + m12 c ddth_w - n12 sin th_b          = -tau + c_w phi_dot   (1)
//   wheel: m12 c ddth_b + m22 ddth_w - m12 s dth_b^2 + n22 sin a = tau - c_w phi_dot (2)
// The printed eq (6) and the sign of eq (9) are wrong (DESIGN.md section 4); the terms
// below are the solution of (1)-(2), checked against a direct 2x2 solve in the tests.

#include <cmath>

#include "firmware/model/robot_params.hpp"

namespace twip {

template <typename T>
struct TwipAffineT {
  T mbar;  // kg^2 m^4, det of the mass matrix, eq (5)
  T f1;    // rad/s^2, ddtheta_b at zero torque: a1 / Mbar (eq 6 corrected, + damping)
  T g1;    // rad/s^2 per N m, b1 / Mbar, eq (7)
  T f2;    // rad/s^2, ddtheta_w at zero torque: a2 / Mbar (eq 8, + damping)
  T g2;    // rad/s^2 per N m, b2 / Mbar, eq (9) with its sign corrected
};

template <typename T>
TwipAffineT<T> twip_affine(const InertiaTermsT<T>& m, T c_w, T theta_b, T dtheta_b,
                           T dtheta_w, T alpha) {
  using std::cos;
  using std::sin;
  const T c = cos(theta_b + alpha);
  const T s = sin(theta_b + alpha);
  const T sin_b = sin(theta_b);
  const T sin_a = sin(alpha);
  const T damping = c_w * (dtheta_w - dtheta_b);  // N m, opposes the motor like -tau
  const T mbar = m.m11 * m.m22 - m.m12 * m.m12 * c * c;                          // (5)
  const T b1 = -(m.m22 + m.m12 * c);                                             // (7)
  const T b2 = m.m11 + m.m12 * c;                                                // (9)
  const T a1 = m.m22 * m.n12 * sin_b - m.m12 * m.m12 * s * c * dtheta_b * dtheta_b +
               m.m12 * m.n22 * sin_a * c - b1 * damping;                         // (6)
  const T a2 = -m.m12 * c * m.n12 * sin_b + m.m11 * m.m12 * s * dtheta_b * dtheta_b -
               m.m11 * m.n22 * sin_a - b2 * damping;                             // (8)
  const T inv = T(1) / mbar;  // mbar >= m11 m22 - m12^2 > 0 for any angle
  return TwipAffineT<T>{mbar, a1 * inv, b1 * inv, a2 * inv, b2 * inv};
}

using TwipAffine = TwipAffineT<float>;

// eq (1)-(2) linearised at upright rest on flat ground (theta_b = alpha = 0, zero rates):
//   ddth_b = a_b th_b + g1 (tau - c_w phi_dot),  ddth_w = a_w th_b + g2 (tau - c_w phi_dot)
// The damping enters with the torque (matched), so it moves no zero dynamics of a surface.
template <typename T>
struct UprightLinearT {
  T mbar;  // kg^2 m^4, m11 m22 - m12^2
  T a_b;   // 1/s^2, m22 n12 / Mbar: the body's gravity divergence
  T a_w;   // 1/s^2, -m12 n12 / Mbar: the wheel's reaction to the body's tilt
  T g1;    // rad/s^2 per N m, -(m22 + m12) / Mbar (eq 7 at upright)
  T g2;    // rad/s^2 per N m, (m11 + m12) / Mbar (eq 9 at upright)

  static UprightLinearT from(const InertiaTermsT<T>& m) {
    const T mbar = m.m11 * m.m22 - m.m12 * m.m12;
    return UprightLinearT{mbar, m.m22 * m.n12 / mbar, -m.m12 * m.n12 / mbar, -(m.m22 + m.m12) / mbar,
                          (m.m11 + m.m12) / mbar};
  }
};

}  // namespace twip
