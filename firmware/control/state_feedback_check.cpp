#include "firmware/control/state_feedback_check.hpp"

#include "firmware/model/twip_model.hpp"

namespace twip {

StateFeedbackCheck check_state_feedback(const RobotParams& robot, const std::array<float, 4>& gain) {
  const auto rp = robot.as<double>();
  const auto lin = UprightLinearT<double>::from(InertiaTermsT<double>::from(rp));
  // The torque reaching the wheel is tau - c_w (dth_w - dth_b): fold the damping into K.
  const double k1 = gain[0], k2 = gain[1] + rp.c_w, k3 = gain[2], k4 = gain[3] - rp.c_w;
  // det(pI - A - B K) of ddth_b = a_b th_b + g1 K x, ddth_w = a_w th_b + g2 K x: the cross
  // terms g1 g2 (k2 k4 - k4 k2) and g1 g2 (k2 k3 - k3 k2) cancel, leaving
  const double gravity = lin.a_b * lin.g2 - lin.a_w * lin.g1;  // 1/(kg m^2 s^2): n12 / Mbar
  StateFeedbackCheck out{};
  out.poly[3] = -(lin.g1 * k2 + lin.g2 * k4);
  out.poly[2] = -(lin.a_b + lin.g1 * k1 + lin.g2 * k3);
  out.poly[1] = k4 * gravity;
  out.poly[0] = k3 * gravity;
  const double a0 = out.poly[0], a1 = out.poly[1], a2 = out.poly[2], a3 = out.poly[3];
  out.stable = a0 > 0.0 && a1 > 0.0 && a2 > 0.0 && a3 > 0.0 && a3 * a2 > a1 &&
               a3 * a2 * a1 > a1 * a1 + a3 * a3 * a0;
  return out;
}

}  // namespace twip
