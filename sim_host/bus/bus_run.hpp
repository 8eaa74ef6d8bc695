#pragma once
// A scenario run with the firmware on the other end of a CAN bus: the plant, its sensor
// models and the run log are sim_host/sil/scenario_run.hpp's run_scenario (the very loop
// twip-sim runs), and the controller is the bus. In lockstep the plant is the time master
// (PlantBusNode: frames, SYNC(k), wait for both torques); free-running, `pace` waits for
// the next tick of the caller's clock and the plant uses whatever arrived.
//
// The log columns from the firmware (references, estimates, mode, torque demand) come from
// its trace frames, as float32: the same floats the in-process run logs. Holding the robot
// until release and expressing the reference in the plant's path position follow
// sim_host/sil/scenario_run.cpp's scenario_controller exactly, so a lockstep log is byte
// for byte the in-process one.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "hal/can_bus.hpp"
#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/bus/plant_bus_node.hpp"
#include "sim_host/report/run_log.hpp"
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
  // every this many ticks (for a firmware that follows the remote reference, the PIL image).
  uint32_t drive_every_ticks = 0;
  // >= 0: s of simulated time after release when the operator presses e-stop (held to the end).
  double estop_at_s = -1.0;
  // Before each tick's frames (log clocks, transport-level faults such as garbage datagrams).
  std::function<void(uint32_t tick, bool faults_active)> on_tick;
};

struct BusRunResult {
  RunResult run;
  PlantBusCounters bus;
  uint32_t ticks_on_bus = 0;  // ticks published, held ones included
  bool firmware_idled = false;  // both drivers were sent to idle after the stop
};

// Throws FirmwareLost, ScenarioError (the scenario), std::invalid_argument (bad options).
BusRunResult run_on_bus(const Scenario& scenario, hal::CanBus& bus, const BusRunOptions& options, RunLog* log);

}  // namespace twip::sim
