#pragma once
// What the operator does over a run, as a scenario's [[command]] entries (or a twip-teleop
// --script file): from each entry's time until the next entry's, the remote holds that
// speed and yaw-rate target and that request (a level, like a held button), or sends
// nothing at all (silent: a radio dropout). Times are seconds since power-up, the
// firmware's first tick; the run log's t_s starts at release (first BALANCE tick).
//
//   [[command]]
//   time = 0.0          # s since power-up, strictly increasing from entry to entry
//   speed = 0.0         # m/s, |speed| <= 2 (the drive frame's range); default 0
//   yaw_rate = 0.0      # rad/s, left positive, |yaw_rate| <= 3; default 0
//   request = "arm"     # "none" | "arm" | "disarm" | "estop" | "reset"; default "none"
//   silent = false      # true: nothing is sent until the next entry; default false
//
// Before the first entry the remote sends nothing.

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "firmware/protocol/drive_command.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

struct OperatorStep {
  double t_s = 0.0;             // from this time on (s since power-up)
  double speed_mps = 0.0;       // path speed target, forward positive
  double yaw_rate_radps = 0.0;  // yaw-rate target, left positive
  protocol::OperatorRequest request = protocol::OperatorRequest::kNone;
  bool silent = false;          // no frame at all while this step holds
};

struct OperatorTimeline {
  std::vector<OperatorStep> steps;  // t_s strictly increasing

  // The timeline of a file without [[command]]: the operator sends none from t = 0 and
  // presses arm from kDefaultArmAt_s on, so the firmware, in STANDBY by then (10 ticks of
  // fresh sensors), sees the arm as an edge and the robot balances at rest (speed and yaw
  // rate 0). The 0.1 s leave a real-time firmware that boots late time to see the release.
  static OperatorTimeline arm_at_start();

  // The step holding at `t_s`; nullptr before the first one.
  const OperatorStep* at(double t_s) const;
};

inline constexpr double kDefaultArmAt_s = 0.1;  // s since power-up

// "none", "arm", ... as in the drive frame (protocol::to_string); false if unknown.
bool operator_request_from_name(const std::string& name, protocol::OperatorRequest& request);

// The [[command]] array of `root` (which must be the whole file), or arm_at_start() when
// there is none. ScenarioError names file, line and key (command[3].speed).
OperatorTimeline read_operator_timeline(TomlFields& root);

// A twip-teleop --script file: only [[command]] entries, at least one.
OperatorTimeline load_operator_script(const std::string& path);

}  // namespace twip::sim
