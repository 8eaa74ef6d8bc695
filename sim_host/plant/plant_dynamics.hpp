#pragma once
// The equations of motion of the planar TWIP on a curved wheel-centre path, by Lagrange
// (sim_host/plant/README.md has the derivation). With a = alpha, S = sin(th_b + a),
// C = cos(th_b + a), kappa = dalpha/ds of the centre path and u = tau - c_w (dth_w - dth_b)
// - friction:
//   wheel: m22 ddth_w + m12 C ddth_b - m12 S dth_b^2 + n22 sin a = u          (eq 2)
//   body:  m11 ddth_b + m12 C ddth_w - m12 S r kappa dth_w^2 - n12 sin th_b = -u
// The body equation is the paper's eq (1) plus the centripetal term r kappa dth_w^2, which
// the paper's fixed-slope model drops (kappa = 0 there).
// Yaw psi about the vertical, with J(th_b) = j0 + j_pitch sin^2 th_b (README.md, "Yaw"):
//   body row: + j_pitch sin th_b cos th_b dpsi^2 on the right (the turn's centrifugal pull)
//   yaw:      J ddpsi + 2 j_pitch sin th_b cos th_b dth_b dpsi = k (tau_R - tau_L) - c_w k^2 dpsi
//             - yaw friction,  k = track / (2 r)
// With dpsi = 0 and tau_R = tau_L every added term is an exact zero: the planar rows are
// bit for bit the planar model.

#include <cmath>

#include "firmware/model/robot_params.hpp"

namespace twip::sim {

// What the dynamics need of the ground at the current contact: no angle, only its sin/cos,
// and the curvature of the wheel-centre path as a fraction kappa = num / den (positive =
// valley; harmonic ground: kappa_g / (1 - r kappa_g)), so that its division can share one
// reciprocal with the mass matrix's.
struct PathGeometry {
  double sin_a = 0.0;
  double cos_a = 1.0;
  double kappa_num_pm = 0.0;
  double kappa_den = 1.0;
};

struct PlantCoefficients {
  twip::InertiaTermsT<double> terms;
  double r_m;
  double c_w;
  double coulomb_total_nm;   // both motors together
  double inv_coulomb_width;  // 1 / smoothing width of the Coulomb friction, s/rad
  twip::YawTermsT<double> yaw;
};

// The motors' torques as generalised forces: planar tau_L + tau_R on [theta_w, -theta_b],
// and the difference tau_R - tau_L, which acts on psi through k.
struct MotorTorques {
  double planar_nm = 0.0;
  double diff_nm = 0.0;
};

struct Accelerations {
  double ddtheta_w;
  double ddtheta_b;
  double friction_nm;    // planar Coulomb friction torque on the wheel (opposes dphi/dt)
  double inv_kappa_den;  // 1 / geometry kappa_den, a by-product
  double ddpsi;
  double friction_yaw_nm;  // k (F_R - F_L): the wheels' friction as a yaw torque
};

// Coulomb friction smoothed as F tanh(dphi / w): viscous-like within w of zero relative
// speed, so a wheel at rest does not chatter between +-F.
// Each wheel's friction acts on its own relative rate dphi -+ k dpsi (left, right).
// sb, cb = sin, cos of theta_b.
inline Accelerations generalised_accelerations(const PlantCoefficients& k, const PathGeometry& g,
                                               double sb, double cb, double dtheta_w,
                                               double dtheta_b, double dpsi, MotorTorques tau) {
  const auto& t = k.terms;
  const auto& y = k.yaw;
  const double S = sb * g.cos_a + cb * g.sin_a;
  const double C = cb * g.cos_a - sb * g.sin_a;
  const double dphi = dtheta_w - dtheta_b;
  const double spin = y.k_track * dpsi;
  double friction = 0.0, friction_yaw = 0.0;
  if (k.coulomb_total_nm != 0.0) {
    const double half = 0.5 * k.coulomb_total_nm;
    const double left = half * std::tanh((dphi - spin) * k.inv_coulomb_width);
    const double right = half * std::tanh((dphi + spin) * k.inv_coulomb_width);
    friction = left + right;
    friction_yaw = y.k_track * (right - left);
  }
  const double u = tau.planar_nm - k.c_w * dphi - friction;
  const double rhs_w = u + t.m12 * S * dtheta_b * dtheta_b - t.n22 * g.sin_a;
  const double sc = sb * cb;
  const double j = y.j0 + y.j_pitch * sb * sb;
  const double ddpsi = (y.k_track * tau.diff_nm - k.c_w * y.k_track * spin - friction_yaw -
                        2.0 * y.j_pitch * sc * dtheta_b * dpsi) /
                       j;
  // rhs_b = rhs_b0 + cent / den; both rows are scaled by den and divided by det * den.
  const double rhs_b0 = -u + t.n12 * sb + y.j_pitch * sc * dpsi * dpsi;
  const double cent = t.m12 * S * k.r_m * g.kappa_num_pm * dtheta_w * dtheta_w;
  const double mc = t.m12 * C;
  const double det = t.m11 * t.m22 - mc * mc;
  const double inv = 1.0 / (det * g.kappa_den);
  return Accelerations{((t.m11 * rhs_w - mc * rhs_b0) * g.kappa_den - mc * cent) * inv,
                       ((t.m22 * rhs_b0 - mc * rhs_w) * g.kappa_den + t.m22 * cent) * inv, friction,
                       det * inv, ddpsi, friction_yaw};
}

}  // namespace twip::sim
