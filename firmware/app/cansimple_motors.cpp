#include "firmware/app/cansimple_motors.hpp"

namespace twip::app {

const char* CanSimpleMotorsParams::validate() const {
  for (const auto& m : motor) {
    if (const char* bad = m.validate()) return bad;
  }
  if (motor[0].node_id == motor[1].node_id) return "motor.node_id";
  if (heartbeat_timeout_ticks == 0) return "heartbeat_timeout_ticks";
  if (max_frames_per_read == 0) return "max_frames_per_read";
  if (generation != protocol::odrive::Generation::k05 && generation != protocol::odrive::Generation::k06)
    return "generation";
  return nullptr;
}

}  // namespace twip::app
