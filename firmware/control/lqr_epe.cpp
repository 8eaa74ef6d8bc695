#include "firmware/control/lqr_epe.hpp"

#include <cmath>

#include "firmware/control/state_feedback_check.hpp"
#include "firmware/loop/clamp_abs.hpp"
#include "firmware/loop/param_checks.hpp"
#include "firmware/loop/ticks.hpp"

namespace twip {

const char* LqrEpe::Params::validate(const RobotParams& robot) const {
  if (robot.validate() != nullptr) return "robot";
  for (float k : gain)
    if (!std::isfinite(k)) return "gain";
  if (!non_negative_finite(position_gain_scale)) return "position_gain_scale";
  if (!positive_finite(position_error_limit_m)) return "position_error_limit_m";
  if (!positive_finite(position_error_steep_m) || position_error_steep_m > position_error_limit_m)
    return "position_error_steep_m";
  if (!(position_full_slope_rad >= 0.0f && position_full_slope_rad < 1.5f)) return "position_full_slope_rad";
  if (!(position_steep_slope_rad > position_full_slope_rad && position_steep_slope_rad < 1.5f))
    return "position_steep_slope_rad";
  if (!(lean_max_rad > 0.0f && lean_max_rad < 1.5f)) return "lean_max_rad";
  // Around the lean the feedback is gain with the position term scaled by k_p.
  if (!check_state_feedback(robot, {gain[0], gain[1], position_gain_scale * gain[2], gain[3]}).stable) return "gain";
  if (trim.validate() != nullptr) return "trim";
  if (lead.validate() != nullptr || lead.dt_s != trim.dt_s) return "lead";
  if (!(adapt_after_s >= 0.0f && adapt_after_s <= 60.0f)) return "adapt_after_s";
  if (!(scale_after_s >= 0.0f && scale_after_s <= adapt_after_s)) return "scale_after_s";
  if (!positive_finite(hold_lean_max_rad)) return "hold_lean_max_rad";
  if (!non_negative_finite(trust_speed_error_mps)) return "trust_speed_error_mps";
  if (!positive_finite(trust_width_mps)) return "trust_width_mps";
  if (!std::isfinite(trust_lean_scale_min)) return "trust_lean_scale_min";
  if (!non_negative_finite(trust_signed_max_mps)) return "trust_signed_max_mps";
  if (!non_negative_finite(one_wheel_deadband_radps)) return "one_wheel_deadband_radps";
  if (!positive_finite(one_wheel_width_radps)) return "one_wheel_width_radps";
  if (!positive_finite(one_wheel_decay_s) || one_wheel_decay_s < trim.dt_s) return "one_wheel_decay_s";
  return nullptr;
}

LqrEpe::LqrEpe(const RobotParams& robot, const Params& params)
    : p_(params),
      r_m_(robot.r),
      n12_(InertiaTerms::from(robot).n12),
      inv_n22_(1.0f / InertiaTerms::from(robot).n22),
      s_full_(std::sin(params.position_full_slope_rad)),
      inv_steep_width_(1.0f / (std::sin(params.position_steep_slope_rad) - s_full_)),
      position_clip_span_(params.position_error_limit_m - params.position_error_steep_m),
      s_max_(std::sin(params.lean_max_rad)),
      s_hold_max_(std::sin(std::fmin(params.hold_lean_max_rad, params.lean_max_rad))),
      one_wheel_decay_(params.trim.dt_s / params.one_wheel_decay_s),
      inv_one_wheel_width_(1.0f / params.one_wheel_width_radps),
      trim_(params.trim),
      lead_(params.lead),
      adapt_ticks_(ticks_of(params.adapt_after_s, params.trim.dt_s)),
      scale_ticks_(ticks_of(params.scale_after_s, params.trim.dt_s)) {}

ControllerOutput LqrEpe::update(const ControllerInput& in) {
  const float inv_r = 1.0f / r_m_;
  const float d = in.wheel_disturbance_nm;
  // eq (10) with d = n22 sin(alpha): the true equilibrium lean; the measured pitch reads it
  // plus the attitude estimate's offset, which the trim learns. Until the scale learns, a body
  // heavier than the model's is asked for more lean than it needs: held to hold_lean_max_rad.
  const float theta_eq = std::asin(clamp_abs(d / n12_, ticks_ < adapt_ticks_ ? s_hold_max_ : s_max_));
  // The lead is held for the first adapt_ticks_ ticks after the release; the scale learns from
  // tick scale_ticks_ on.
  if (ticks_ <= adapt_ticks_) ++ticks_;
  const float theta_scaled = theta_eq * (1.0f + trim_.scale());
  const float speed_error_mps = in.dtheta_w_radps * r_m_ - in.vel_ref_mps;
  const float lead = lead_.update(theta_scaled, speed_error_mps, ticks_ <= adapt_ticks_);
  const float offset =
      trim_.update(in.theta_b_rad, theta_eq, in.dtheta_b_radps, speed_error_mps, in.saturated, ticks_ >= scale_ticks_);
  // Off its speed with the error of the other sign than the lean (behind on a climb, ahead on a
  // descent), a body the fit found to need more lean than the model's leans too little: taking
  // lean away would add to the error it shows.
  const bool short_of_lean = trim_.scale() > p_.trust_lean_scale_min && speed_error_mps * theta_scaled < 0.0f &&
                             std::fabs(speed_error_mps) <= p_.trust_signed_max_mps;
  const float beyond_trust_mps = std::fabs(speed_error_mps) - p_.trust_speed_error_mps;
  const float excess = short_of_lean || !(beyond_trust_mps > 0.0f) ? 0.0f : beyond_trust_mps / p_.trust_width_mps;
  trust_ = 1.0f / (1.0f + excess * excess);
  // A slope change only one wheel meets (a bump under it) is no equilibrium to lean ahead for:
  // the wheels' yaw rate parting from the gyro's, held at its peak, weighs the lead down.
  const float mismatch = std::fabs(in.wheel_yaw_mismatch_radps);
  if (mismatch > one_wheel_radps_)
    one_wheel_radps_ = mismatch;
  else if (std::isfinite(mismatch))
    one_wheel_radps_ += (mismatch - one_wheel_radps_) * one_wheel_decay_;
  float lead_weighted = lead;
  if (one_wheel_radps_ > p_.one_wheel_deadband_radps) {
    const float q = (one_wheel_radps_ - p_.one_wheel_deadband_radps) * inv_one_wheel_width_;
    lead_weighted = lead / (1.0f + q * q);
  }
  const float theta_ref = trust_ * (theta_scaled + lead_weighted + offset);
  // The position term's clip narrows where the slope's torque leaves less for it: pushed
  // for the path on a steep descent, a body held at the torque limit could not be caught.
  // (Comparisons, not fminf / fmaxf: those are library calls on the M4.)
  float e_max = p_.position_error_limit_m;
  const float steep = (std::fabs(d) * inv_n22_ - s_full_) * inv_steep_width_;
  if (steep > 0.0f) e_max -= (steep < 1.0f ? steep : 1.0f) * position_clip_span_;
  const float e_pos = clamp_abs(in.pos_ref_m - r_m_ * in.theta_w_rad, e_max);
  ControllerOutput out;
  out.tau_nm = trust_ * d + p_.gain[0] * (in.theta_b_rad - theta_ref) + p_.gain[1] * in.dtheta_b_radps -
               p_.position_gain_scale * p_.gain[2] * e_pos * inv_r +
               p_.gain[3] * (in.dtheta_w_radps - in.vel_ref_mps * inv_r);
  out.theta_b_ref_rad = theta_ref;
  return out;
}

}  // namespace twip
