#include "firmware/control/torque_allocator.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {
namespace {

float clamp(float v, float lo, float hi) { return v > hi ? hi : (v < lo ? lo : v); }

}  // namespace

const char* TorqueAllocator::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(max_torque_nm)) return "max_torque_nm";
  if (!positive_finite(slew_nmps)) return "slew_nmps";
  return nullptr;
}

TorqueAllocation TorqueAllocator::update(float tau_nm, float yaw_nm) {
  TorqueAllocation out;
  if (!std::isfinite(tau_nm) || !std::isfinite(yaw_nm)) {
    last_nm_ = {};
    out.nonfinite_input = true;
    return out;
  }
  const float max = p_.max_torque_nm;
  const float tau = clamp(tau_nm, -2.0f * max, 2.0f * max);
  const float yaw_room = 2.0f * (max - 0.5f * std::fabs(tau));
  const float yaw = clamp(yaw_nm, -yaw_room, yaw_room);
  out.clipped = tau != tau_nm || yaw != yaw_nm;
  out.tau_clipped = tau != tau_nm;
  out.yaw_clipped = yaw != yaw_nm;
  const std::array<float, kWheelCount> wanted{0.5f * (tau - yaw), 0.5f * (tau + yaw)};
  const float step = p_.slew_nmps * p_.dt_s;
  for (int i = 0; i < kWheelCount; ++i) {
    const float limited = clamp(wanted[i], last_nm_[i] - step, last_nm_[i] + step);
    out.slew_limited = out.slew_limited || limited != wanted[i];
    out.torque_nm[i] = limited;
    last_nm_[i] = limited;
  }
  out.tau_nm = out.torque_nm[0] + out.torque_nm[1];
  return out;
}

}  // namespace twip
