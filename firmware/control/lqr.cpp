#include "firmware/control/lqr.hpp"

#include <cmath>

#include "firmware/control/state_feedback_check.hpp"

namespace twip {

const char* Lqr::Params::validate(const RobotParams& robot) const {
  if (const char* bad = robot.validate()) return bad;
  for (float k : gain)
    if (!std::isfinite(k)) return "gain";
  if (!check_state_feedback(robot, gain).stable) return "gain";
  return nullptr;
}

ControllerOutput Lqr::update(const ControllerInput& in) const {
  const float inv_r = 1.0f / r_m_;
  const float e_wheel = in.theta_w_rad - in.pos_ref_m * inv_r;
  const float e_wheel_rate = in.dtheta_w_radps - in.vel_ref_mps * inv_r;
  ControllerOutput out;
  out.tau_nm = p_.gain[0] * in.theta_b_rad + p_.gain[1] * in.dtheta_b_radps +
               p_.gain[2] * e_wheel + p_.gain[3] * e_wheel_rate;  // eq (29), tau = -u
  return out;
}

}  // namespace twip
