#include "firmware/control/state_feedback_check.hpp"

#include <Eigen/Dense>

#include "firmware/model/twip_model.hpp"

namespace twip {

StateFeedbackCheck check_state_feedback(const RobotParams& robot, const std::array<float, 4>& gain) {
  const auto rp = robot.as<double>();
  const auto lin = UprightLinearT<double>::from(InertiaTermsT<double>::from(rp));
  // The torque reaching the wheel is tau - c_w (dth_w - dth_b): fold the damping into K.
  const Eigen::RowVector4d k(gain[0], gain[1] + rp.c_w, gain[2], gain[3] - rp.c_w);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 1) = 1.0;
  a(2, 3) = 1.0;
  a.row(1) = lin.g1 * k;
  a(1, 0) += lin.a_b;
  a.row(3) = lin.g2 * k;
  a(3, 0) += lin.a_w;
  // Faddeev-LeVerrier: det(pI - A) = p^4 + a3 p^3 + a2 p^2 + a1 p + a0.
  StateFeedbackCheck out{};
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int n = 1; n <= 4; ++n) {
    const Eigen::Matrix4d am = a * m;
    const double coeff = -am.trace() / n;
    out.poly[static_cast<size_t>(4 - n)] = coeff;
    m = am + coeff * Eigen::Matrix4d::Identity();
  }
  const double a0 = out.poly[0], a1 = out.poly[1], a2 = out.poly[2], a3 = out.poly[3];
  out.stable = a0 > 0.0 && a1 > 0.0 && a2 > 0.0 && a3 > 0.0 && a3 * a2 > a1 &&
               a3 * a2 * a1 > a1 * a1 + a3 * a3 * a0;
  return out;
}

}  // namespace twip
