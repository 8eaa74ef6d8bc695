#include "firmware/app/cansimple_motors.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip::app {

const char* CanSimpleMotorsParams::validate() const {
  for (const auto& m : motor) {
    if (const char* bad = m.validate()) return bad;
  }
  if (motor[0].node_id == motor[1].node_id) return "motor.node_id";
  if (!positive_finite(dt_s)) return "dt_s";
  if (!(heartbeat_timeout_s <= 3600.0f) || ticks_of(heartbeat_timeout_s, dt_s) == 0) return "heartbeat_timeout_s";
  if (max_frames_per_read == 0) return "max_frames_per_read";
  if (generation != protocol::odrive::Generation::k05 && generation != protocol::odrive::Generation::k06)
    return "generation";
  return nullptr;
}

}  // namespace twip::app
