#include "firmware/control/reference_generator.hpp"

#include <cmath>

#include "firmware/loop/clamp_abs.hpp"
#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* ReferenceGenerator::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(max_speed_mps)) return "max_speed_mps";
  if (!positive_finite(max_accel_mps2)) return "max_accel_mps2";
  if (!positive_finite(remote_timeout_s)) return "remote_timeout_s";
  if (!positive_finite(max_yaw_rate_radps)) return "max_yaw_rate_radps";
  if (!positive_finite(max_yaw_accel_radps2)) return "max_yaw_accel_radps2";
  return nullptr;
}

void ReferenceGenerator::reset(float pos_m) {
  ref_ = Reference{};
  ref_.pos_m = std::isfinite(pos_m) ? pos_m : 0.0f;
  pos_carry_m_ = 0.0f;
  remote_mps_ = 0.0f;
  remote_yaw_radps_ = 0.0f;
  remote_age_s_ = 0.0f;
  remote_valid_ = false;
}

// Highest speed toward the target from which a stop at exactly max_accel still lands on
// it: v'^2 = 2 a (e - (v + v') dt / 2) for the next tick's speed v', the trapezoid
// integration used below, so the move stops on the target without overshoot.
float ReferenceGenerator::position_speed(float target_pos_m, float cruise_mps) const {
  const float e = target_pos_m - ref_.pos_m;
  const float dir = e >= 0.0f ? 1.0f : -1.0f;
  const float a_dt = p_.max_accel_mps2 * p_.dt_s;
  const float disc = a_dt * a_dt +
                     4.0f * p_.max_accel_mps2 * (2.0f * dir * e - dir * ref_.vel_mps * p_.dt_s);
  const float brake = disc > 0.0f ? 0.5f * (std::sqrt(disc) - a_dt) : 0.0f;
  return dir * (brake < cruise_mps ? brake : cruise_mps);
}

float ReferenceGenerator::speed_target(const Command& cmd, bool& rejected) {
  if (cmd.remote_fresh) {
    remote_valid_ = std::isfinite(cmd.remote_speed_mps) && std::isfinite(cmd.remote_yaw_rate_radps);
    rejected = rejected || !remote_valid_;
    remote_mps_ = remote_valid_ ? cmd.remote_speed_mps : 0.0f;
    remote_yaw_radps_ = remote_valid_ ? cmd.remote_yaw_rate_radps : 0.0f;
    remote_age_s_ = 0.0f;
  } else if (remote_valid_) {
    remote_age_s_ += p_.dt_s;
    remote_valid_ = remote_age_s_ <= p_.remote_timeout_s;
  }
  switch (cmd.reference) {
    case ReferenceMode::kVelocity:
      rejected = rejected || !std::isfinite(cmd.target_speed_mps);
      return std::isfinite(cmd.target_speed_mps) ? cmd.target_speed_mps : 0.0f;
    case ReferenceMode::kRemote:
      return remote_valid_ ? remote_mps_ : 0.0f;
    case ReferenceMode::kPosition: {
      if (!std::isfinite(cmd.target_pos_m) || !std::isfinite(cmd.target_speed_mps)) {
        rejected = true;
        return 0.0f;
      }
      const float asked = std::fabs(cmd.target_speed_mps);
      return position_speed(cmd.target_pos_m, asked > 0.0f ? asked : p_.max_speed_mps);
    }
  }
  rejected = true;  // unknown mode: stop
  return 0.0f;
}

// Called after speed_target(), which keeps the remote command's freshness.
float ReferenceGenerator::yaw_rate_target(const Command& cmd, bool& rejected) const {
  if (cmd.reference == ReferenceMode::kRemote) return remote_valid_ ? remote_yaw_radps_ : 0.0f;
  if (!std::isfinite(cmd.target_yaw_rate_radps)) {
    rejected = true;
    return 0.0f;
  }
  return cmd.target_yaw_rate_radps;
}

Reference ReferenceGenerator::update(const Command& cmd) {
  bool rejected = false;
  const float target = clamp_abs(speed_target(cmd, rejected), p_.max_speed_mps);
  const float yaw_target = clamp_abs(yaw_rate_target(cmd, rejected), p_.max_yaw_rate_radps);
  const float w0 = ref_.yaw_rate_radps;
  const float w1 = w0 + clamp_abs(yaw_target - w0, p_.max_yaw_accel_radps2 * p_.dt_s);
  ref_.yaw_rate_radps = w1;
  ref_.yaw_accel_radps2 = (w1 - w0) / p_.dt_s;
  const float v0 = ref_.vel_mps;
  const float v1 = v0 + clamp_abs(target - v0, p_.max_accel_mps2 * p_.dt_s);
  // Kahan-compensated trapezoid integration of the speed.
  const float step = 0.5f * (v0 + v1) * p_.dt_s - pos_carry_m_;
  const float pos = ref_.pos_m + step;
  pos_carry_m_ = (pos - ref_.pos_m) - step;
  ref_.pos_m = pos;
  ref_.vel_mps = v1;
  ref_.acc_mps2 = (v1 - v0) / p_.dt_s;
  ref_.input_rejected = rejected;
  return ref_;
}

}  // namespace twip
