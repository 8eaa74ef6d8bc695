#pragma once
// LQR design for the balancing controller (host only, double precision).
//
// Usage:
//   auto lin = twip::lqr::linearise_upright(twip::RobotParamsT<double>{}, /*c_w=*/0.0);
//   Eigen::Matrix<double, 1, 4> k = twip::lqr::lqr_gain(lin, q_diag, r);  // tau = +k x_err
//   std::array<float, 4> gain = twip::lqr::balance_gain_for(firmware_robot);  // host runners
//
// The model is eq (1)-(2) linearised at the upright rest state on flat ground
// (theta_b = 0, alpha = 0, zero rates), with u = tau the planar motor torque. The CARE
// A'P + PA - P B R^-1 B' P + Q = 0 is solved with the matrix sign function of the
// Hamiltonian (Newton iteration with determinant scaling), which needs no ordered Schur form.

#include <Eigen/Dense>
#include <array>

#include "firmware/model/robot_params.hpp"

namespace twip::lqr {

using Mat4 = Eigen::Matrix<double, 4, 4>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Gain = Eigen::Matrix<double, 1, 4>;

struct LinearModel {
  Mat4 a;  // d(x_dot)/dx at upright, x = [theta_b, dtheta_b, theta_w, dtheta_w]
  Vec4 b;  // d(x_dot)/dtau, 1/(kg m^2)
};

// Jacobians of eq (1)-(2) at upright rest on flat ground; c_w overrides params.c_w.
LinearModel linearise_upright(const RobotParamsT<double>& params, double c_w);

// Stabilising solution P of the CARE for diagonal Q (q_diag) and scalar R > 0.
// Throws std::runtime_error if the iteration does not converge or the residual is large.
Mat4 solve_care(const Mat4& a, const Vec4& b, const Mat4& q, double r);

// The gain in the firmware's sign: tau = +K (x - x_ref), i.e. K = -R^-1 B' P. With the
// DESIGN.md sign convention this is the paper's positive K (eq 29 uses u = -tau).
Gain lqr_gain(const LinearModel& model, const Vec4& q_diag, double r);

// True when a and b have the same m_w, m_b, I_b, I_w, r, l_c and g (what the design sees).
bool same_planar_robot(const RobotParams& a, const RobotParams& b);

// The balancing gain a host runner gives the firmware for `robot`: the compiled-in set
// (lqr_gains.hpp) when `robot` is the one it was designed for (lqr_gains::kRobot), else the
// CARE on `robot` with the set's Q, R and damping. Throws std::runtime_error if the CARE fails.
std::array<float, 4> balance_gain_for(const RobotParams& robot);

}  // namespace twip::lqr
