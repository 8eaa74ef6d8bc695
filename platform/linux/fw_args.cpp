#include "platform/linux/fw_args.hpp"

#include <cmath>

#include "firmware/control/reference_generator.hpp"
#include "platform/linux/flag_number.hpp"
#include "platform/linux/flag_odrive.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"

namespace twip::platform {

namespace {

double number(const std::string& flag, const std::string& text) { return flag_number<FwUsageError>(flag, text); }

// The controller table's names (a deprecated one with its note); "none" (the simulator's zero
// torque) is not firmware.
ControllerKind controller(const std::string& name) {
  if (const std::optional<ControllerKind> kind = sim::firmware_controller_from_name(name)) return *kind;
  const std::string expected = " (expected " + std::string(kControllerKindNames) + ")";
  if (name == sim::kNoControllerName)
    throw FwUsageError("--controller: '" + name + "' is not a firmware controller" + expected);
  throw FwUsageError("--controller: unknown controller '" + name + "'" + expected);
}

}  // namespace

std::string fw_usage() {
  return "usage: twip-fw [--bus URL] [--rate HZ] [--controller " + std::string(kControllerKindChoices) + "]\n"
         "               [--lockstep] [--log FILE] [--candump FILE] [--duration S]\n"
         "               [--scenario FILE.toml | --robot ROBOT.toml] [--speed MPS] [--priority N] [--no-trace]\n"
         "               [--odrive 0.5|0.6] [--param-file FILE]\n"
         "  --bus        socketcan:IFNAME | udp:HOST:PORT[,peer=HOST:PORT] (default udp:127.0.0.1:0,peer=127.0.0.1:11898)\n"
         "               | slcan:/dev/ttyACM0[,bitrate=1000000] (a USB-CAN adapter speaking SLCAN)\n"
         "  --odrive     the wheel drivers' ODrive firmware generation (default: motor.odrive, 0.6; 0.5 = ODrive v3.x)\n"
         "  --lockstep   tick on the time master's SYNC (twip-plant); default: real time on CLOCK_MONOTONIC\n"
         "  --scenario   take robot, encoder, torque limit, controller and reference from a scenario file\n"
         "  --robot      take the firmware's whole configuration from a robot file (robots/wip-bot.toml is the default)\n"
         "  --log        per-tick telemetry CSV; --candump every frame in candump -L format\n"
         "  --param-file the parameter store (two copies, as the board's flash); a copy in it replaces\n"
         "               every table setting the scenario or robot file gives; twip-param reads and writes it over the bus\n"
         "exit: 0 done or stopped (SIGINT/SIGTERM, NMT Stop), 2 bad input, 3 lost the bus peer\n";
}

FwArgs parse_fw_args(const std::vector<std::string>& args) {
  FwArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    const auto value = [&]() -> const std::string& { return flag_value<FwUsageError>(args, i); };
    const auto file_value = [&]() -> const std::string& { return flag_file<FwUsageError>(args, i); };
    if (f == "--help" || f == "-h") {
      a.help = true;
    } else if (f == "--bus") {
      a.bus = value();
    } else if (f == "--rate") {
      a.rate_hz = flag_whole<FwUsageError>(f, value(), 10, 10000);
    } else if (f == "--controller") {
      a.controller = controller(value());
    } else if (f == "--lockstep") {
      a.lockstep = true;
    } else if (f == "--log") {
      a.log_file = file_value();
    } else if (f == "--candump") {
      a.candump_file = file_value();
    } else if (f == "--duration") {
      a.duration_s = flag_seconds<FwUsageError>(f, value());
    } else if (f == "--scenario") {
      a.scenario_file = file_value();
    } else if (f == "--robot") {
      a.robot_file = file_value();
    } else if (f == "--speed") {
      a.speed_mps = number(f, value());
      const double limit = ReferenceGenerator::Params{}.max_speed_mps;
      if (!(std::fabs(*a.speed_mps) <= limit))
        throw FwUsageError("--speed: beyond the firmware's limit of " + std::to_string(limit).substr(0, 4) +
                           " m/s (ReferenceGenerator max_speed_mps)");
    } else if (f == "--priority") {
      a.priority = static_cast<int>(flag_whole<FwUsageError>(f, value(), 1, 99));
    } else if (f == "--odrive") {
      a.odrive = flag_odrive<FwUsageError>(f, value());
    } else if (f == "--param-file") {
      a.param_file = file_value();
    } else if (f == "--no-trace") {
      a.trace = false;
    } else {
      throw FwUsageError("unknown flag '" + f + "' (try --help)");
    }
  }
  if (!a.scenario_file.empty() && !a.robot_file.empty())
    throw FwUsageError("--robot and --scenario both configure the robot: a scenario names its robot file ([robot] file)");
  return a;
}

}  // namespace twip::platform
