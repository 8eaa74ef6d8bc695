#pragma once
// The test stand's boot protocol, shared by every way the firmware is run unattended
// (twip-sim in process, twip-fw, the PIL image and its host replay): ask for BALANCE while
// the supervisor is in STANDBY, until it has accepted once; a later fault is not retried
// (FAULT is latched and needs an operator's reset).
//
//   BalanceRequest request(base_command);
//   out = loop.step(frame, request.next());
//   request.saw(out.telemetry.mode);

#include "firmware/loop/command.hpp"
#include "firmware/loop/control_output.hpp"

namespace twip::app {

class BalanceRequest {
 public:
  explicit BalanceRequest(const Command& base) : base_(base) { base_.request = ModeRequest::kNone; }

  // The command for the next tick.
  Command next() const {
    Command c = base_;
    if (mode_ == Mode::kStandby && !released_) c.request = ModeRequest::kArm;
    return c;
  }
  // The mode the loop reported for the tick just run.
  void saw(Mode mode) {
    mode_ = mode;
    released_ = released_ || mode == Mode::kBalance;
  }
  // BALANCE has been reached once.
  bool released() const { return released_; }

 private:
  Command base_;
  Mode mode_ = Mode::kBoot;
  bool released_ = false;
};

}  // namespace twip::app
