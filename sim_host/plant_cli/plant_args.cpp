#include "sim_host/plant_cli/plant_args.hpp"

#include "platform/linux/flag_number.hpp"
#include "platform/linux/flag_odrive.hpp"

namespace twip::sim {

namespace {

double number(const std::string& flag, const std::string& text) { return platform::flag_number<PlantUsageError>(flag, text); }

double percent(const std::string& flag, const std::string& text) {
  const double v = number(flag, text);
  if (!(v >= 0.0 && v <= 100.0)) throw PlantUsageError(flag + ": expected 0..100 (percent)");
  return v / 100.0;
}

uint32_t whole(const std::string& flag, const std::string& text, double lo, double hi) {
  return platform::flag_whole<PlantUsageError>(flag, text, lo, hi);
}

}  // namespace

const char* plant_usage() {
  return "usage: twip-plant [--scenario] FILE.toml [--bus URL] [--lockstep] [--log FILE] [--candump FILE]\n"
         "                  [--seed N] [--duration S] [--timeout-ms MS] [--start-timeout-ms MS]\n"
         "                  [--drop-sensor PCT] [--drop-torque PCT] [--latency TICKS] [--heartbeat-error]\n"
         "                  [--heartbeat-missing] [--garbage-every TICKS] [--fault-at S] [--priority N]\n"
         "                  [--odrive 0.5|0.6] [--operator URL] [--no-timeline] [--pace]\n"
         "  emulates the two ODrive drivers and the IMU of the scenario's robot on the bus;\n"
         "  --odrive: the emulated drivers' ODrive firmware generation (default 0.6)\n"
         "  --lockstep makes it the time master (SYNC each tick, waits for the torques)\n"
         "  faults start --fault-at seconds after the firmware released the robot (default 0)\n"
         "  the scenario's [[command]] timeline (default: arm at once) is played as drive frames\n"
         "  unless --no-timeline; --operator URL relays another bus (twip-teleop's) to the firmware:\n"
         "  its frames go out at the start of the next tick, the firmware's telemetry comes back;\n"
         "  --pace runs the lockstep ticks at wall-clock speed, for a person or a script to drive\n"
         "exit: 0 run complete, 2 bad input, 3 lost the firmware\n";
}

PlantArgs parse_plant_args(const std::vector<std::string>& args) {
  PlantArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    const auto value = [&]() -> const std::string& { return platform::flag_value<PlantUsageError>(args, i); };
    const auto file_value = [&]() -> const std::string& { return platform::flag_file<PlantUsageError>(args, i); };
    if (f == "--help" || f == "-h") {
      a.help = true;
    } else if (f == "--scenario") {
      a.scenario_file = file_value();
    } else if (f == "--bus") {
      a.bus = value();
    } else if (f == "--lockstep") {
      a.lockstep = true;
    } else if (f == "--log") {
      a.log_file = file_value();
    } else if (f == "--candump") {
      a.candump_file = file_value();
    } else if (f == "--seed") {
      a.seed = whole(f, value(), 0, 4294967295.0);
    } else if (f == "--duration") {
      a.duration_s = platform::flag_seconds<PlantUsageError>(f, value());
    } else if (f == "--timeout-ms") {
      a.timeout_ms = whole(f, value(), 1, 60000);
    } else if (f == "--start-timeout-ms") {
      a.start_timeout_ms = whole(f, value(), 1, 600000);
    } else if (f == "--drop-sensor") {
      a.faults.sensor_loss = percent(f, value());
    } else if (f == "--drop-torque") {
      a.faults.torque_loss = percent(f, value());
    } else if (f == "--latency") {
      a.faults.latency_ticks = whole(f, value(), 0, 1000);
    } else if (f == "--heartbeat-error") {
      a.faults.heartbeat_error = true;
    } else if (f == "--heartbeat-missing") {
      a.faults.heartbeat_missing = true;
    } else if (f == "--garbage-every") {
      a.faults.garbage_every_ticks = whole(f, value(), 1, 1000000);
    } else if (f == "--fault-at") {
      a.fault_at_s = number(f, value());
      if (a.fault_at_s < 0.0) throw PlantUsageError("--fault-at: expected seconds >= 0");
    } else if (f == "--odrive") {
      a.odrive = platform::flag_odrive<PlantUsageError>(f, value());
    } else if (f == "--operator") {
      a.operator_bus = value();
    } else if (f == "--no-timeline") {
      a.play_timeline = false;
    } else if (f == "--pace") {
      a.pace = true;
    } else if (f == "--priority") {
      a.priority = static_cast<int>(whole(f, value(), 1, 99));
    } else if (!f.empty() && f[0] != '-' && a.scenario_file.empty()) {
      a.scenario_file = f;
    } else {
      throw PlantUsageError("unknown flag '" + f + "' (try --help)");
    }
  }
  if (!a.help && a.scenario_file.empty()) throw PlantUsageError("no scenario file (try --help)");
  if (a.pace && !a.lockstep) throw PlantUsageError("--pace needs --lockstep (free-running is paced already)");
  return a;
}

}  // namespace twip::sim
