#include "sim_host/bus/bus_run.hpp"

#include <chrono>
#include <memory>

#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/sil/test_stand_arm.hpp"

namespace twip::sim {

namespace {

constexpr uint32_t kStartPollUs = 50000;

PlantBusNode::Params node_params(const Scenario& s, protocol::odrive::Generation odrive) {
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

}  // namespace

BusRunResult run_on_bus(const Scenario& s, hal::CanBus& bus, const BusRunOptions& opt, RunLog* log) {
  const PlantBusNode::Params params = node_params(s, opt.odrive);
  if (const char* bad = params.validate()) throw std::invalid_argument(std::string("bus node: bad ") + bad);
  if (const char* bad = opt.faults.validate()) throw std::invalid_argument(std::string("faults: bad ") + bad);
  PlantBusNode node(bus, params, opt.faults, s.run.seed);
  BusRunResult result;
  wait_armed(node, opt.start_timeout_us);

  const double r = s.plant.robot.r;
  const float speed_mps = static_cast<float>(s.reference.speed_mps);
  const bool lockstep = !opt.pace;
  bool released = false;
  TestStandArm arm;  // twip-sim's test-stand operator, here as drive frames
  bool arm_pressed = false;
  double offset_m = 0.0;
  uint32_t tick = 0;
  const TickController controller = [&](const SensorFrame& frame, double t_s, const PlantState& plant) {
    const bool faults_active = released && t_s >= opt.fault_at_s;
    node.set_faults_active(faults_active);
    if (opt.on_tick) opt.on_tick(tick, faults_active);
    if (!lockstep) {
      opt.pace();
      node.drain();
    }
    // The operator's press and its release, each as one frame before the tick's SYNC: the
    // tick twip-sim's in-process loop sees them too.
    const ModeRequest request = arm.next();
    if (released && opt.estop_at_s >= 0.0 && t_s >= opt.estop_at_s) {
      node.send_operator(ModeRequest::kEstop);
    } else if (request == ModeRequest::kArm || arm_pressed) {
      node.send_operator(request);
    } else if (released && opt.drive_every_ticks > 0 && tick % opt.drive_every_ticks == 0) {
      node.send_operator(ModeRequest::kNone, speed_mps);
    }
    arm_pressed = request == ModeRequest::kArm;
    node.publish(tick, frame, lockstep);
    if (lockstep) {
      switch (node.wait_torques(opt.firmware_timeout_us)) {
        case PlantBusNode::Wait::kTorques:
          break;
        case PlantBusNode::Wait::kTimeout:
          throw FirmwareLost("lost the firmware: no torque command for tick " + std::to_string(tick) + " within " +
                             std::to_string(opt.firmware_timeout_us / 1000) + " ms");
        case PlantBusNode::Wait::kBusError:
          throw FirmwareLost("lost the firmware: the bus failed at tick " + std::to_string(tick));
      }
      if (!node.trace().complete)
        throw FirmwareLost("the firmware sent no trace frames for tick " + std::to_string(tick) +
                           " (twip-fw must not run with --no-trace in lockstep)");
    }
    ++tick;
    const FirmwareTrace& tr = node.trace();
    arm.saw(tr.command.mode);
    released = released || tr.command.mode == Mode::kBalance;
    const FirmwareReport report{tr.command.mode,          tr.position.pos_m,           tr.command.tau_cmd_nm,
                                tr.reference.pos_ref_m,   tr.reference.vel_ref_mps,    tr.estimate.theta_b_ref_rad,
                                tr.estimate.alpha_hat_rad};
    TickDecision d = firmware_decision(report, released, r, plant, offset_m);
    // A disabled loop sends +0 and -0 Nm (mirrored motor): the plant gets exact zeros, as in process.
    if (tr.command.enable) d.tau_nm = node.drivers().wheel_torque(node.motor_torque_nm());
    return d;
  };
  result.run = run_scenario(s, controller, log);
  result.ticks_on_bus = tick;

  // End of run: NMT Stop; the firmware answers with zero torque and both drivers idle.
  node.send_stop();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(opt.firmware_timeout_us);
  while (!node.idled() && std::chrono::steady_clock::now() < deadline) node.take_one(kStartPollUs);
  result.firmware_idled = node.idled();
  result.bus = node.counters();
  return result;
}

}  // namespace twip::sim
