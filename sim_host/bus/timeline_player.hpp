#pragma once
// Plays an operator timeline as drive frames at the remote's 50 Hz on the simulated tick
// clock: at every tick k that is a multiple of the frame period, the step holding at
// k * tick_s (s since power-up) is sent, unless it is silent or the timeline has not begun.
// The plant side of the bus plays it (twip-sim in process, twip-plant in lockstep) before
// the tick's sensor frames, so both runs give the firmware the same frames at the same tick.
// A `when_ready` step sends "none" until the firmware's status frame, passed to
// observe_arm_ready(), has said arm_ready while the step holds; then its request.

#include <cstdint>
#include <optional>

#include "hal/can_frame.hpp"
#include "sim_host/bus/drive_command_sender.hpp"
#include "sim_host/scenario/operator_timeline.hpp"

namespace twip::sim {

class TimelinePlayer {
 public:
  // Throws std::invalid_argument for a tick that is not positive and finite.
  TimelinePlayer(const OperatorTimeline& timeline, double tick_s);

  // The latest Telemetry_Status's arm_ready flag, as the operator reads it off the robot.
  void observe_arm_ready(bool arm_ready) { arm_ready_ = arm_ready; }

  // The command the remote sends at `tick`, if any (the counter is the sender's).
  std::optional<protocol::DriveCommand> command_for(uint32_t tick);
  // The same as a frame from this player's own sender.
  std::optional<hal::CanFrame> frame_for(uint32_t tick);

  uint32_t period_ticks() const { return period_ticks_; }

 private:
  ReadyWatcher operator_;
  double tick_s_;
  uint32_t period_ticks_;
  DriveCommandSender sender_;
  bool arm_ready_ = false;  // last observed status flag
};

}  // namespace twip::sim
