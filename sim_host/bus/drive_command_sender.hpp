#pragma once
// The transmitter of an operator's remote: every frame it sends carries the next rolling
// counter (+1 mod 16) and the frame's CRC, as the receiver's sequence check expects. Used by
// the timeline player of twip-sim / twip-plant and by twip-teleop.

#include <cstdint>

#include "firmware/protocol/drive_command.hpp"
#include "hal/can_frame.hpp"

namespace twip::sim {

// The remote's frame rate: 50 Hz, a hobby radio's update rate.
inline constexpr double kDriveCommandPeriod_s = 0.02;

class DriveCommandSender {
 public:
  // The next frame: the targets and the request held now (`command.counter` is ignored).
  hal::CanFrame next(protocol::DriveCommand command) {
    command.counter = counter_;
    counter_ = static_cast<uint8_t>((counter_ + 1u) % protocol::kDriveCounterModulo);
    return protocol::encode_drive_command(command);
  }

 private:
  uint8_t counter_ = 0;
};

}  // namespace twip::sim
