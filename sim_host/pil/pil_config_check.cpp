#include "sim_host/pil/pil_config_check.hpp"

#include <cmath>

#include "firmware/protocol/drive_command.hpp"
#include "platform/qemu-netduinoplus2/pil_config.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"

namespace twip::sim {

namespace {

bool same_motor(const protocol::MotorParams& a, const protocol::MotorParams& b) {
  return a.node_id == b.node_id && a.gear_ratio == b.gear_ratio && a.direction == b.direction &&
         a.encoder_cpr == b.encoder_cpr;
}

bool same_robot(const RobotParams& a, const RobotParams& b) {
  return a.m_w == b.m_w && a.m_b == b.m_b && a.I_b == b.I_b && a.I_w == b.I_w && a.r == b.r && a.l_c == b.l_c &&
         a.g == b.g && a.c_w == b.c_w;
}

}  // namespace

std::string pil_config_mismatch(const Scenario& s) {
  if (s.controller != qemu::kPilController)
    return std::string("controller '") + controller_name(s.controller) + "' (the image runs " +
           controller_kind_name(qemu::kPilController) + ")";
  const auto want = FirmwareInTheLoop::Params::for_scenario(s, qemu::kPilController);
  const app::FirmwareAppParams have = qemu::pil_app_params();
  const Command cmd = qemu::pil_command();
  if (std::abs(s.plant.tick_s * TWIP_CONTROL_RATE_HZ - 1.0) > 1e-12)
    return "plant tick (the image runs at " + std::to_string(TWIP_CONTROL_RATE_HZ) + " Hz)";
  if (!same_robot(want.loop.robot, have.loop.robot)) return "robot parameters (the image models the paper's robot)";
  if (want.loop.allocator.max_torque_nm != have.loop.allocator.max_torque_nm) return "motor torque limit (the image: 19 Nm)";
  if (want.loop.odometry.counts_per_rev != have.loop.odometry.counts_per_rev) return "encoder counts per turn";
  if (!same_motor(want.motors.left, have.motors.motor[0]) || !same_motor(want.motors.right, have.motors.motor[1]))
    return "motor mounting";
  if (cmd.reference != ReferenceMode::kRemote || want.command.reference != ReferenceMode::kVelocity ||
      !(std::abs(s.reference.speed_mps) <= protocol::kMaxDriveSpeedMps))
    return "reference (the image follows a speed from drive frames: a [reference] speed within 2 m/s)";
  return {};
}

}  // namespace twip::sim
