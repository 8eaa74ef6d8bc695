#pragma once
// twip-plant's command line (the program: main.cpp here). Parsing never exits: bad input throws PlantUsageError with one
// line (main prints it and exits 2).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/protocol/odrive_cansimple.hpp"
#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/scenario/one_line.hpp"

namespace twip::sim {

// One line whatever the arguments hold (an argument may contain a newline).
class PlantUsageError : public std::runtime_error {
 public:
  explicit PlantUsageError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

struct PlantArgs {
  std::string scenario_file;                   // --scenario FILE.toml (or the one positional argument)
  std::string bus = "udp:127.0.0.1:11898";     // --bus URL (can_bus_url.hpp)
  bool lockstep = false;                       // --lockstep: be the time master (SYNC per tick)
  std::string log_file;                        // --log: run log CSV (DESIGN.md section 5)
  std::string candump_file;                    // --candump: every frame, candump -L
  std::optional<uint64_t> seed;                // --seed: overrides [run] seed
  std::optional<double> duration_s;            // --duration: overrides [run] duration
  uint32_t timeout_ms = 1000;                  // --timeout-ms: silence that means the firmware is lost
  uint32_t start_timeout_ms = 10000;           // --start-timeout-ms: wait for the firmware to arm
  sim::BusFaults faults{};                     // --drop-sensor PCT --drop-torque PCT --latency TICKS
                                               // --heartbeat-error --heartbeat-missing --garbage-every TICKS
  protocol::odrive::Generation odrive = protocol::odrive::Generation::k06;  // --odrive 0.5|0.6: emulated drivers
  double fault_at_s = 0.0;                     // --fault-at S: faults start S after release
  int priority = 80;                           // --priority: SCHED_FIFO (real time)
  std::string operator_bus;                    // --operator URL: relay the operator's remote (twip-teleop)
  bool play_timeline = true;                   // --no-timeline: the scenario's [[command]] is not played
  bool pace = false;                           // --pace: lockstep at wall-clock speed (a person drives)
  bool help = false;
};

PlantArgs parse_plant_args(const std::vector<std::string>& args);  // without argv[0]
const char* plant_usage();

}  // namespace twip::sim
