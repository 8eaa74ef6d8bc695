#pragma once
// The operator of an unattended test stand (twip-sim in process, and twip-plant's drive
// frames in lockstep, sim_host/bus/bus_run.cpp): presses arm on every tick after the
// firmware has reported STANDBY, until it reports BALANCE, then releases the button for
// good. The firmware arms on the press (the released -> arm edge, DESIGN.md section 7); a
// later fault or disarm is not retried. A scenario's [[command]] timeline replaces it.
//
//   TestStandArm arm;
//   command.request = arm.next();
//   out = loop.step(frame, command);
//   arm.saw(out.telemetry.mode);

#include "firmware/loop/command.hpp"
#include "firmware/loop/control_output.hpp"

namespace twip::sim {

class TestStandArm {
 public:
  // The request level held for the next tick.
  ModeRequest next() const {
    return mode_ == Mode::kStandby && !released_ ? ModeRequest::kArm : ModeRequest::kNone;
  }
  // The mode the firmware reported for the tick just run.
  void saw(Mode mode) {
    mode_ = mode;
    released_ = released_ || mode == Mode::kBalance;
  }
  // BALANCE has been reached once.
  bool released() const { return released_; }

 private:
  Mode mode_ = Mode::kBoot;
  bool released_ = false;
};

}  // namespace twip::sim
