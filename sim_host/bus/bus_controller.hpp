#pragma once
// The plant's side of a tick with the firmware across a CAN bus, as run_scenario's
// TickController: before the tick's frames the caller's hooks run; in lockstep the node
// publishes the sensor frames and SYNC(k), waits for both Set_Input_Torque and reads the
// firmware's trace frames; free-running it publishes on the caller's clock and uses what
// arrived. The log's view of the tick is firmware_decision() of the trace, so whatever
// carries the frames (UDP to twip-fw, SocketCAN, the in-process bus of twip-sim) logs the
// same bytes.

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>

#include "firmware/protocol/odrive_cansimple.hpp"
#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/bus/plant_bus_node.hpp"
#include "sim_host/bus/timeline_player.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace twip::sim {

// The firmware stopped answering (or never armed the drivers): one line, for exit code 3.
class FirmwareLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BusRunOptions {
  BusFaults faults{};
  protocol::odrive::Generation odrive = protocol::odrive::Generation::k06;  // the emulated drivers' firmware
  double fault_at_s = 0.0;                 // s of simulated time after release when faults start
  uint32_t firmware_timeout_us = 1000000;  // silence after SYNC that means the firmware is lost
  uint32_t start_timeout_us = 10000000;    // wait for the firmware to arm both drivers
  std::function<void()> pace;              // free-running: wait for the next tick; empty = lockstep
  // > 0: from release on, the operator sends the scenario's reference speed in a drive frame
  // every this many ticks instead of the timeline (for a firmware that follows the remote
  // reference, the PIL image).
  uint32_t drive_every_ticks = 0;
  // >= 0: s of simulated time after release when the operator presses e-stop (held to the end).
  double estop_at_s = -1.0;
  // Before each tick's frames (log clocks, transport-level faults such as garbage datagrams).
  std::function<void(uint32_t tick, bool faults_active)> on_tick;
  // Play the scenario's [[command]] timeline as the operator's drive frames; false when
  // the operator is another node on the bus (twip-teleop).
  bool play_timeline = true;
  // Every frame the plant's node takes from the bus (twip-plant relays telemetry with it).
  std::function<void(const hal::CanFrame&)> tap;
};

// The emulated drivers of a scenario: its encoder resolution, ODrive's 10 Hz heartbeat, the
// `odrive` firmware generation they emulate.
PlantBusNode::Params plant_node_params(const Scenario& scenario, protocol::odrive::Generation odrive);

// Takes frames until the firmware has armed both drivers; throws FirmwareLost after `timeout_us`.
void wait_armed(PlantBusNode& node, uint32_t timeout_us);

class BusController {
 public:
  // Keeps references to `node` and `options`.
  BusController(PlantBusNode& node, const BusRunOptions& options, const Scenario& scenario);

  // The kinematics are not used: a firmware across the bus gets no oracle slope.
  TickDecision operator()(const SensorFrame& frame, double t_s, const PlantState& plant, const PlantKinematics&);

  uint32_t ticks() const { return tick_; }  // ticks published, held ones included

 private:
  PlantBusNode& node_;
  const BusRunOptions& options_;
  double r_;
  float reference_speed_mps_;
  std::optional<TimelinePlayer> operator_;
  DriveCommandSender remote_;  // one counter for every drive frame the plant's side sends
  bool released_ = false;
  uint32_t release_tick_ = 0;  // the first tick after the release ([[fault]] times count from it)
  double offset_m_ = 0.0;
  uint32_t tick_ = 0;
};

}  // namespace twip::sim
