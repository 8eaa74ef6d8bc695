#pragma once
// twip-teleop's command line. Parsing never exits: bad input throws TeleopUsageError with
// one line (main prints it and exits 2).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace twip::platform {

class TeleopUsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TeleopInput { kKeyboard, kJoystick, kScript };

struct TeleopArgs {
  std::string bus = "udp:127.0.0.1:0,peer=127.0.0.1:11899";  // --bus URL (can_bus_url.hpp)
  TeleopInput input = TeleopInput::kKeyboard;
  std::string joystick;                // --joystick PATH (/dev/input/js0)
  std::string script;                  // --script FILE ([[command]] entries)
  std::optional<double> duration_s;    // --duration S: script mode, default last entry + 1 s
  double speed_step_mps = 0.1;         // --speed-step: one arrow key press
  double yaw_step_radps = 0.2;         // --yaw-step: one arrow key press
  double max_speed_mps = 1.0;          // --max-speed: full stick / keyboard limit (<= 2)
  double max_yaw_rate_radps = 1.5;     // --max-yaw-rate: full stick / keyboard limit (<= 3)
  uint32_t axis_speed = 1;             // --axis-speed N: stick axis for speed (pushed forward = negative)
  uint32_t axis_yaw = 0;               // --axis-yaw N: stick axis for yaw rate (pushed left = negative)
  uint32_t button_arm = 0;             // --button-arm N
  uint32_t button_estop = 1;           // --button-estop N
  uint32_t button_disarm = 2;          // --button-disarm N
  uint32_t button_reset = 3;           // --button-reset N
  double dead_zone = 0.1;              // --dead-zone: fraction of full stick read as zero
  bool help = false;
};

TeleopArgs parse_teleop_args(const std::vector<std::string>& args);  // without argv[0]
const char* teleop_usage();

}  // namespace twip::platform
