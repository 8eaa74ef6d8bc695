#pragma once
// twip-fw's command line. Parsing never exits: bad input throws FwUsageError with one line
// (main prints it and exits 2).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/loop/command.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "sim_host/scenario/one_line.hpp"

namespace twip::platform {

// One line whatever the arguments hold (an argument may contain a newline).
class FwUsageError : public std::runtime_error {
 public:
  explicit FwUsageError(const std::string& what) : std::runtime_error(sim::one_line(what)) {}
};

struct FwArgs {
  std::string bus = "udp:127.0.0.1:0,peer=127.0.0.1:11898";  // --bus URL (can_bus_url.hpp)
  uint32_t rate_hz = 1000;                    // --rate: control rate
  std::optional<ControllerKind> controller;   // --controller (default: the scenario's, else the robot file's)
  bool lockstep = false;                      // --lockstep: tick on the time master's SYNC
  std::string log_file;                       // --log: per-tick telemetry CSV
  std::string candump_file;                   // --candump: every frame, candump -L
  std::optional<double> duration_s;           // --duration: stop after this many seconds of ticks
  std::string scenario_file;                  // --scenario: configure robot/controller/reference from it
  std::string robot_file;                     // --robot: the firmware's configuration from a robot file
  std::optional<double> speed_mps;            // --speed: reference path speed
  int priority = 80;                          // --priority: SCHED_FIFO priority (real time)
  bool trace = true;                          // --no-trace: no full-resolution trace frames
  std::optional<protocol::odrive::Generation> odrive;  // --odrive 0.5|0.6: drivers' firmware (default: the configuration's motor.odrive)
  std::string param_file;                     // --param-file: the parameter store's flash, in a file
  bool help = false;
};

FwArgs parse_fw_args(const std::vector<std::string>& args);  // without argv[0]
std::string fw_usage();

}  // namespace twip::platform
