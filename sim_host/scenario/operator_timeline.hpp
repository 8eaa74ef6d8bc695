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
//   when_ready = false  # true (request = "arm" only): like an operator watching the ready
//                       # light, the remote sends "none" until the firmware's status frame
//                       # says arm_ready (upright, still, IMU calibrated), then presses
//
// Before the first entry the remote sends nothing.

#include <optional>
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
  bool when_ready = false;      // the request waits for the firmware's arm_ready (kArm only)
};

struct OperatorTimeline {
  std::vector<OperatorStep> steps;  // t_s strictly increasing

  // The timeline of a file without [[command]]: from t = 0 the operator sends none until the
  // firmware says arm_ready (STANDBY, upright, still, the IMU's standstill calibration done:
  // about 2 s after power-up), then presses arm, so the firmware sees the arm as an edge and
  // the robot balances at rest (speed and yaw rate 0).
  static OperatorTimeline arm_at_start();

  // The step holding at `t_s`; nullptr before the first one.
  const OperatorStep* at(double t_s) const;
};

// Plays the steps for an operator who watches the firmware's ready light: the drive command
// for the step holding at `t_s` (nullopt before the first step and while a silent one
// holds). A when_ready step's request is sent only once arm_ready has been observed while
// that step holds; until then the remote sends "none". twip-sim and twip-plant feed it the
// simulated tick's time (TimelinePlayer), twip-teleop --script its wall clock.
class ReadyWatcher {
 public:
  explicit ReadyWatcher(const OperatorTimeline& timeline) : timeline_(timeline) {}
  std::optional<protocol::DriveCommand> command_at(double t_s, bool arm_ready);

 private:
  OperatorTimeline timeline_;
  const OperatorStep* ready_step_ = nullptr;  // the when_ready step that has seen arm_ready
};

// "none", "arm", ... as in the drive frame (protocol::to_string); false if unknown.
bool operator_request_from_name(const std::string& name, protocol::OperatorRequest& request);

// The [[command]] array of `root` (which must be the whole file), or arm_at_start() when
// there is none. ScenarioError names file, line and key (command[3].speed).
OperatorTimeline read_operator_timeline(TomlFields& root);

// A twip-teleop --script file: only [[command]] entries, at least one.
OperatorTimeline load_operator_script(const std::string& path);

}  // namespace twip::sim
