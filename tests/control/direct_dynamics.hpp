#pragma once
// Test-only, independent of twip_model.hpp: eq (1)-(2) as written (mass matrix times
// accelerations = generalised forces), solved as a 2x2 linear system in double.

#include <Eigen/Dense>
#include <cmath>

#include "firmware/model/robot_params.hpp"

namespace twip::test {

struct Accel {
  double ddtheta_b;
  double ddtheta_w;
};

// x = [theta_b, dtheta_b, theta_w, dtheta_w]; tau on the wheel, -tau on the body.
inline Accel direct_accel(const RobotParamsT<double>& p, const Eigen::Vector4d& x, double alpha,
                          double tau) {
  const double m11 = p.I_b + p.m_b * p.l_c * p.l_c;
  const double m12 = p.m_b * p.r * p.l_c;
  const double m22 = p.I_w + (p.m_b + p.m_w) * p.r * p.r;
  const double c = std::cos(x(0) + alpha);
  const double phi_dot = x(3) - x(1);
  Eigen::Matrix2d m;
  m << m11, m12 * c, m12 * c, m22;
  const Eigen::Vector2d rhs(
      p.m_b * p.g * p.l_c * std::sin(x(0)) - tau + p.c_w * phi_dot,
      m12 * std::sin(x(0) + alpha) * x(1) * x(1) - (p.m_w + p.m_b) * p.g * p.r * std::sin(alpha) +
          tau - p.c_w * phi_dot);
  const Eigen::Vector2d q = m.partialPivLu().solve(rhs);
  return {q(0), q(1)};
}

inline Eigen::Vector4d direct_xdot(const RobotParamsT<double>& p, const Eigen::Vector4d& x,
                                   double alpha, double tau) {
  const Accel a = direct_accel(p, x, alpha, tau);
  return {x(1), a.ddtheta_b, x(3), a.ddtheta_w};
}

// d xdot / dx at x = 0 by central differences of step h: the linearisation of a state
// function xdot(x) at the upright rest state.
template <typename XDot>
Eigen::Matrix4d jacobian_at_rest(const XDot& xdot, double h = 1e-6) {
  Eigen::Matrix4d a;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d dx = Eigen::Vector4d::Zero();
    dx(j) = h;
    a.col(j) = (xdot(dx) - xdot(-dx)) / (2 * h);
  }
  return a;
}

}  // namespace twip::test
