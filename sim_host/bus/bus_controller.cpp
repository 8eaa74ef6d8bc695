#include "sim_host/bus/bus_controller.hpp"

#include <algorithm>
#include <chrono>
#include <string>

namespace twip::sim {

namespace {
constexpr uint32_t kStartPollUs = 50000;
}

PlantBusNode::Params plant_node_params(const Scenario& s, protocol::odrive::Generation odrive) {
  PlantBusNode::Params p;
  p.motors = MotorDrivers::Params::with_encoder_cpr(s.sensors.wheel.counts_per_rev);
  p.motors.generation = odrive;
  const double beats_per_s = 10.0;  // ODrive's default heartbeat rate
  p.heartbeat_every_ticks = static_cast<uint32_t>(std::max(1.0, 1.0 / (beats_per_s * s.plant.tick_s)));
  return p;
}

void wait_armed(PlantBusNode& node, uint32_t timeout_us) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(timeout_us);
  while (!node.armed()) {
    if (std::chrono::steady_clock::now() >= deadline)
      throw FirmwareLost("no firmware: the drivers were not armed (closed-loop torque control) within " +
                         std::to_string(timeout_us / 1000) + " ms");
    node.take_one(kStartPollUs);
  }
}

BusController::BusController(PlantBusNode& node, const BusRunOptions& options, const Scenario& scenario)
    : node_(node),
      options_(options),
      r_(scenario.plant.robot.r),
      reference_speed_mps_(static_cast<float>(scenario.reference.speed_mps)) {
  if (options.play_timeline) operator_.emplace(scenario.commands, scenario.plant.tick_s);
}

TickDecision BusController::operator()(const SensorFrame& frame, double t_s, const PlantState& plant,
                                       const PlantKinematics&) {
  const BusRunOptions& opt = options_;
  const bool lockstep = !opt.pace;
  const bool faults_active = released_ && t_s >= opt.fault_at_s;
  node_.set_faults_active(faults_active);
  node_.set_fault_clock(released_ ? static_cast<int64_t>(tick_ - release_tick_) : -1);
  if (opt.on_tick) opt.on_tick(tick_, faults_active);
  if (!lockstep) {
    opt.pace();
    node_.drain();
  }
  std::optional<protocol::DriveCommand> drive;
  if (operator_) {
    operator_->observe_arm_ready(node_.status().arm_ready);
    drive = operator_->command_for(tick_);
  }
  if (released_ && opt.estop_at_s >= 0.0 && t_s >= opt.estop_at_s) {
    drive = protocol::DriveCommand{0.0f, 0.0f, protocol::OperatorRequest::kEstop, 0};
  } else if (released_ && opt.drive_every_ticks > 0) {
    drive.reset();
    if (tick_ % opt.drive_every_ticks == 0)
      drive = protocol::DriveCommand{reference_speed_mps_, 0.0f, protocol::OperatorRequest::kNone, 0};
  }
  if (drive) node_.send_frame(remote_.next(*drive));
  node_.publish(tick_, frame, lockstep);
  if (lockstep) {
    switch (node_.wait_torques(opt.firmware_timeout_us)) {
      case PlantBusNode::Wait::kTorques:
        break;
      case PlantBusNode::Wait::kTimeout:
        throw FirmwareLost("lost the firmware: no torque command for tick " + std::to_string(tick_) + " within " +
                           std::to_string(opt.firmware_timeout_us / 1000) + " ms");
      case PlantBusNode::Wait::kBusError:
        throw FirmwareLost("lost the firmware: the bus failed at tick " + std::to_string(tick_));
    }
    if (!node_.trace().complete && node_.sync_sent())
      throw FirmwareLost("the firmware sent no trace frames for tick " + std::to_string(tick_) +
                         " (twip-fw must not run with --no-trace in lockstep)");
  }
  ++tick_;
  const FirmwareTrace& tr = node_.trace();
  if (!released_ && tr.command.mode == Mode::kBalance) release_tick_ = tick_;
  released_ = released_ || tr.command.mode == Mode::kBalance;
  const FirmwareReport report{tr.command.mode,        tr.position.pos_m,        tr.command.tau_cmd_nm,
                              tr.reference.pos_ref_m, tr.reference.vel_ref_mps, tr.estimate.theta_b_ref_rad,
                              tr.estimate.alpha_hat_rad, tr.yaw.yaw_rate_ref_radps, tr.command.tracking_hold};
  TickDecision d = firmware_decision(report, released_, r_, plant, offset_m_);
  // The plant gets what the drivers apply: a disabled loop's torque, or an input a driver
  // holds while the firmware's frames do not reach it (a fault). A disabled loop sends +0
  // and -0 Nm (mirrored motor): zeros reach the plant as exact +0, as in process.
  d.tau_nm = node_.drivers().wheel_torque(node_.motor_torque_nm());
  if (!tr.command.enable)
    for (double& t : d.tau_nm) t = t == 0.0 ? 0.0 : t;
  return d;
}

}  // namespace twip::sim
