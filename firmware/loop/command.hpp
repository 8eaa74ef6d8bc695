#pragma once
// What the operator (or a scenario script) asks of the control loop each tick.

#include <cstdint>

#include "firmware/control/controller_kinds.hpp"

namespace twip {

// The operator's request as a LEVEL held this tick (a button held down), the same values as
// the drive-command frame's request byte (protocol::OperatorRequest). The supervisor acts on
// edges: an arm counts only as a kNone -> kArm edge seen in STANDBY (DESIGN.md section 7).
enum class ModeRequest : uint8_t {
  kNone = 0,    // nothing held
  kArm = 1,     // STANDBY -> BALANCE on a new press, when upright and still
  kDisarm = 2,  // BALANCE: ramp the reference to rest, hold, then torque off (STANDBY)
  kEstop = 3,   // any mode: torque zero and drivers idle this tick, latched as FAULT (kEstop)
  kReset = 4,   // FAULT -> STANDBY, only honoured when the fault cause is gone
};

enum class ReferenceMode : uint8_t {
  kVelocity = 0,  // constant speed target_speed_mps, reached under the acceleration limit
  kPosition = 1,  // drive to target_pos_m under speed and acceleration limits, then hold
  kRemote = 2,    // follow remote_speed_mps, remote_yaw_rate_radps while fresh; decay to zero on timeout
};

struct Command {
  ModeRequest request = ModeRequest::kNone;
  ControllerKind controller = ControllerKind::kSmcEpe;
  ReferenceMode reference = ReferenceMode::kVelocity;
  float target_speed_mps = 0.0f;       // path speed for kVelocity
  float target_yaw_rate_radps = 0.0f;  // yaw rate for kVelocity and kPosition (left positive)
  float target_pos_m = 0.0f;           // path position for kPosition
  float remote_speed_mps = 0.0f;       // latest remote command for kRemote
  float remote_yaw_rate_radps = 0.0f;  // latest remote yaw-rate command for kRemote (left positive)
  bool remote_fresh = false;           // a new remote command arrived this tick
  // Simulator diagnostic only (twip-sim --oracle-slope): the controllers and the EPE take
  // slope_override_rad (rad, the true slope under the wheel) instead of the EKF's estimate,
  // so a report can tell estimation cost from control cost. The firmware never sets it.
  bool slope_override = false;
  float slope_override_rad = 0.0f;
};

}  // namespace twip
