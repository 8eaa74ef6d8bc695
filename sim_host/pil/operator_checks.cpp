#include "sim_host/pil/operator_checks.hpp"

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"

namespace twip::sim {

namespace {

namespace od = protocol::odrive;

bool is_request(const RecordedFrame& r, protocol::OperatorRequest want) {
  if (!r.to_firmware || r.frame.extended || r.frame.id != protocol::kDriveCommandId) return false;
  const auto d = protocol::decode_drive_command(r.frame);
  return d.ok() && d.value.request == want;
}

// A Set_Input_Torque from the firmware: set `zero` to whether it asks for +-0 Nm.
bool torque_frame(const RecordedFrame& r, bool& zero) {
  if (r.to_firmware || r.frame.extended || r.frame.id >= protocol::kSyncId) return false;
  const uint8_t node = od::node_of(r.frame.id);
  if (od::cmd_of(r.frame.id) != static_cast<uint8_t>(od::Cmd::kSetInputTorque)) return false;
  const auto d = od::decode_set_input_torque(r.frame, node);
  zero = d.ok() && d.value.torque_nm == 0.0f;
  return true;
}

bool idle_frame(const RecordedFrame& r, uint8_t node) {
  if (r.to_firmware || r.frame.extended || r.frame.id != od::frame_id(node, od::Cmd::kSetAxisState)) return false;
  const auto d = od::decode_set_axis_state(r.frame, node);
  return d.ok() && d.value.requested == od::AxisState::kIdle;
}

}  // namespace

OperatorChecks check_operator(const std::vector<RecordedFrame>& record) {
  OperatorChecks c;
  int after_estop = 0;
  bool left_idle = false, right_idle = false;
  bool first_two_zero = true;
  for (const RecordedFrame& r : record) {
    c.arm_sent = c.arm_sent || is_request(r, protocol::OperatorRequest::kArm);
    c.estop_sent = c.estop_sent || is_request(r, protocol::OperatorRequest::kEstop);
    bool zero = false;
    if (torque_frame(r, zero)) {
      if (!c.arm_sent) {
        ++c.torques_before_arm;
        c.nonzero_before_arm += zero ? 0u : 1u;
      }
      if (c.estop_sent) {
        if (after_estop < 2) first_two_zero = first_two_zero && zero;
        ++after_estop;
        c.nonzero_after_estop += zero ? 0u : 1u;
      }
    }
    if (c.estop_sent) {
      left_idle = left_idle || idle_frame(r, protocol::kLeftMotorNodeId);
      right_idle = right_idle || idle_frame(r, protocol::kRightMotorNodeId);
    }
  }
  c.estop_next_tick_zero = c.estop_sent && after_estop >= 2 && first_two_zero;
  c.idled_after_estop = left_idle && right_idle;
  return c;
}

}  // namespace twip::sim
