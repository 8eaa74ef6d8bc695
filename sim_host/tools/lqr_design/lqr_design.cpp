#include "sim_host/tools/lqr_design/lqr_design.hpp"

#include <cmath>
#include <stdexcept>

#include "firmware/control/lqr_gains.hpp"
#include "firmware/model/twip_model.hpp"

namespace twip::lqr {

LinearModel linearise_upright(const RobotParamsT<double>& params, double c_w) {
  const auto u = UprightLinearT<double>::from(InertiaTermsT<double>::from(params));
  LinearModel lin;
  lin.a.setZero();
  lin.a(0, 1) = 1.0;
  lin.a(2, 3) = 1.0;
  // The torque that reaches the wheel is tau - c_w (dtheta_w - dtheta_b).
  lin.a(1, 0) = u.a_b;
  lin.a(1, 1) = u.g1 * c_w;
  lin.a(1, 3) = -u.g1 * c_w;
  lin.a(3, 0) = u.a_w;
  lin.a(3, 1) = u.g2 * c_w;
  lin.a(3, 3) = -u.g2 * c_w;
  lin.b << 0.0, u.g1, 0.0, u.g2;
  return lin;
}

Mat4 solve_care(const Mat4& a, const Vec4& b, const Mat4& q, double r) {
  if (!(r > 0.0)) throw std::runtime_error("solve_care: R must be positive");
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  Mat8 h;
  h << a, -(b * b.transpose()) / r, -q, -a.transpose();
  // sign(H): its stable invariant subspace, spanned by [I; P], is the kernel of sign(H) + I.
  Mat8 z = h;
  bool converged = false;
  for (int it = 0; it < 100 && !converged; ++it) {
    const Mat8 zi = z.inverse();
    const double scale = std::pow(std::abs(z.determinant()), -1.0 / 8.0);
    const Mat8 next = 0.5 * (scale * z + zi / scale);
    converged = (next - z).norm() <= 1e-13 * next.norm();
    z = next;
  }
  if (!converged) throw std::runtime_error("solve_care: sign iteration did not converge");
  Eigen::Matrix<double, 8, 4> lhs;
  Eigen::Matrix<double, 8, 4> rhs;
  lhs << z.block<4, 4>(0, 4), z.block<4, 4>(4, 4) + Mat4::Identity();
  rhs << -(z.block<4, 4>(0, 0) + Mat4::Identity()), -z.block<4, 4>(4, 0);
  Mat4 p = lhs.colPivHouseholderQr().solve(rhs);
  p = 0.5 * (p + p.transpose());
  const Mat4 residual = a.transpose() * p + p * a - p * b * b.transpose() * p / r + q;
  if (!(residual.norm() <= 1e-8 * (1.0 + p.norm())))
    throw std::runtime_error("solve_care: residual too large");
  return p;
}

Gain lqr_gain(const LinearModel& model, const Vec4& q_diag, double r) {
  const Mat4 p = solve_care(model.a, model.b, q_diag.asDiagonal().toDenseMatrix(), r);
  return -(model.b.transpose() * p) / r;
}



bool same_planar_robot(const RobotParams& a, const RobotParams& b) {
  return a.m_w == b.m_w && a.m_b == b.m_b && a.I_b == b.I_b && a.I_w == b.I_w && a.r == b.r && a.l_c == b.l_c &&
         a.g == b.g;
}

std::array<float, 4> balance_gain_for(const RobotParams& robot) {
  if (same_planar_robot(robot, lqr_gains::kRobot)) return lqr_gains::kGain;
  Vec4 q;
  for (int i = 0; i < 4; ++i) q(i) = lqr_gains::kQDiag[static_cast<size_t>(i)];
  const Gain k = lqr_gain(linearise_upright(robot.as<double>(), lqr_gains::kDampingNmsPerRad), q, lqr_gains::kR);
  return {static_cast<float>(k(0)), static_cast<float>(k(1)), static_cast<float>(k(2)), static_cast<float>(k(3))};
}

}  // namespace twip::lqr
