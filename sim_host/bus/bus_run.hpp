#pragma once
// A scenario run with the firmware on the other end of a CAN bus: the plant, its sensor
// models and the run log are sim_host/sil/scenario_run.hpp's run_scenario (the very loop
// twip-sim runs), and the controller is the bus (BusController). In lockstep the plant is
// the time master (PlantBusNode: frames, SYNC(k), wait for both torques); free-running,
// `pace` waits for the next tick of the caller's clock and the plant uses whatever arrived.
//
// The log columns from the firmware (references, estimates, mode, torque demand) come from
// its trace frames, as float32. twip-sim's in-process run is the same BusController over
// an in-process bus with the same FirmwareApp on its other end, so a lockstep log is byte
// for byte the in-process one.

#include <cstdint>
#include <string>

#include "hal/can_bus.hpp"
#include "sim_host/bus/bus_controller.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

struct BusRunResult {
  RunResult run;
  PlantBusCounters bus;
  uint32_t ticks_on_bus = 0;  // ticks published, held ones included
  bool firmware_idled = false;  // both drivers were sent to idle after the stop
};

// Throws FirmwareLost, ScenarioError (the scenario), std::invalid_argument (bad options).
BusRunResult run_on_bus(const Scenario& scenario, hal::CanBus& bus, const BusRunOptions& options, RunLog* log);

}  // namespace twip::sim
