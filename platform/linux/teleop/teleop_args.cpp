#include "platform/linux/teleop/teleop_args.hpp"

#include "firmware/protocol/drive_command.hpp"
#include "platform/linux/flag_number.hpp"

namespace twip::platform {

const char* teleop_usage() {
  return "usage: twip-teleop [--bus URL] [--joystick PATH | --script FILE [--duration S]]\n"
         "                   [--speed-step MPS] [--yaw-step RADPS] [--max-speed MPS] [--max-yaw-rate RADPS]\n"
         "                   [--axis-speed N] [--axis-yaw N] [--button-arm N] [--button-estop N]\n"
         "                   [--button-disarm N] [--button-reset N] [--dead-zone FRACTION]\n"
         "  the operator's remote: drive frames (id 0x090) at 50 Hz on the bus, one status line\n"
         "  from the firmware's telemetry. Default input: this terminal's keyboard:\n"
         "    up/down speed -/+ step, left/right yaw rate (left turns left), space stop (targets 0),\n"
         "    a arm, d disarm, e e-stop, r reset (each held 0.2 s, like a button), q / Ctrl-C / EOF quit\n"
         "  --joystick: Linux joystick API device; sticks to speed and yaw rate, buttons held = request\n"
         "  --script: a timeline of [[command]] entries (time, speed, yaw_rate, request, silent)\n"
         "  leaving the program (q, Ctrl-C, SIGTERM, EOF, end of script) sends disarm for 0.2 s first\n"
         "exit: 0 done, 2 bad input\n";
}

TeleopArgs parse_teleop_args(const std::vector<std::string>& args) {
  TeleopArgs a;
  bool joystick = false;
  bool script = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    const auto value = [&]() -> const std::string& { return flag_value<TeleopUsageError>(args, i); };
    const auto positive = [&](double hi) {
      const double v = flag_number<TeleopUsageError>(f, value());
      if (!(v > 0.0 && v <= hi)) throw TeleopUsageError(f + ": expected a value in (0, " + std::to_string(hi) + "]");
      return v;
    };
    const auto index = [&] { return flag_whole<TeleopUsageError>(f, value(), 0, 255); };
    if (f == "--help" || f == "-h") {
      a.help = true;
    } else if (f == "--bus") {
      a.bus = value();
    } else if (f == "--joystick") {
      a.joystick = value();
      joystick = true;
    } else if (f == "--script") {
      a.script = value();
      script = true;
    } else if (f == "--duration") {
      a.duration_s = flag_seconds<TeleopUsageError>(f, value());
    } else if (f == "--speed-step") {
      a.speed_step_mps = positive(protocol::kMaxDriveSpeedMps);
    } else if (f == "--yaw-step") {
      a.yaw_step_radps = positive(protocol::kMaxDriveYawRateRadps);
    } else if (f == "--max-speed") {
      a.max_speed_mps = positive(protocol::kMaxDriveSpeedMps);
    } else if (f == "--max-yaw-rate") {
      a.max_yaw_rate_radps = positive(protocol::kMaxDriveYawRateRadps);
    } else if (f == "--axis-speed") {
      a.axis_speed = index();
    } else if (f == "--axis-yaw") {
      a.axis_yaw = index();
    } else if (f == "--button-arm") {
      a.button_arm = index();
    } else if (f == "--button-estop") {
      a.button_estop = index();
    } else if (f == "--button-disarm") {
      a.button_disarm = index();
    } else if (f == "--button-reset") {
      a.button_reset = index();
    } else if (f == "--dead-zone") {
      a.dead_zone = flag_number<TeleopUsageError>(f, value());
      if (!(a.dead_zone >= 0.0 && a.dead_zone < 1.0)) throw TeleopUsageError("--dead-zone: expected 0 <= fraction < 1");
    } else {
      throw TeleopUsageError("unknown flag '" + f + "' (see --help)");
    }
  }
  if (joystick && script) throw TeleopUsageError("--joystick and --script exclude each other");
  if (a.duration_s && !script) throw TeleopUsageError("--duration needs --script");
  if (joystick) a.input = TeleopInput::kJoystick;
  if (script) a.input = TeleopInput::kScript;
  if (a.axis_speed == a.axis_yaw) throw TeleopUsageError("--axis-speed and --axis-yaw must differ");
  return a;
}

}  // namespace twip::platform
