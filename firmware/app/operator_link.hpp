#pragma once
// The operator's link: drive-command frames (firmware/protocol/drive_command.hpp) in, the
// Command of each tick out. A frame is applied only if it decodes (checksum, values, ranges)
// and its rolling counter is the previous frame's + 1 mod 16; every rejection is counted by
// its reason and never applied. After a gap (the first frame, or none for timeout_s) any
// counter starts the sequence again; a skipped counter is rejected and restarts the sequence
// from that frame, so one lost frame costs the next one too, never the whole link.
//
// The request is a level: the last applied frame's request is held until another frame is
// applied, also across a loss, so a link that drops out and comes back never shows the
// supervisor a released button (kNone) it did not send. Speed and yaw rate are handed to the
// reference as a new remote command on the tick a frame is applied; the reference generator
// ramps them to zero once the newest is older than its remote_timeout_s (the loop keeps
// balancing), the timeout this link also calls "not fresh".
//
//   OperatorLink link{OperatorLink::Params{.dt_s = 0.001f, .timeout_s = 0.3f}};
//   link.accept(frame);                  // every frame with the drive-command id
//   Command c = link.command(configured);  // once per tick

#include <cstdint>

#include "firmware/loop/command.hpp"
#include "hal/can_frame.hpp"

namespace twip::app {

struct OperatorLinkCounters {
  uint32_t applied = 0;           // frames applied
  uint32_t bad_checksum = 0;      // DecodeError::kBadChecksum
  uint32_t out_of_range = 0;      // DecodeError::kOutOfRange (|speed| > 2 m/s, |yaw rate| > 3 rad/s)
  uint32_t bad_format = 0;        // any other decode error: length, remote frame, reserved bits, request value
  uint32_t repeated_counter = 0;  // the previous frame's counter again (a stuck or replayed sender)
  uint32_t skipped_counter = 0;   // a counter that skips ahead (frames lost or injected)
};

class OperatorLink {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, the tick command() is called at
    float timeout_s = 0.3f;  // s, no applied frame for longer than this: the link is lost

    const char* validate() const;
  };

  explicit OperatorLink(const Params& params);
  void reset();

  // Takes one drive-command frame (the caller routes the id): applied or counted.
  void accept(const hal::CanFrame& frame);
  // This tick's command: `configured` (controller, reference mode, fixed targets) with the
  // operator's request level and, when a frame was applied since the previous call, the
  // remote speed and yaw rate marked fresh. Advances the link's clock by one tick.
  Command command(const Command& configured);

  // A frame was applied within timeout_s.
  bool fresh() const { return seen_ && age_ticks_ <= timeout_ticks_; }
  const OperatorLinkCounters& counters() const { return counters_; }

 private:
  Params params_;
  uint32_t timeout_ticks_;
  OperatorLinkCounters counters_{};
  ModeRequest request_ = ModeRequest::kNone;
  float speed_mps_ = 0.0f;
  float yaw_rate_radps_ = 0.0f;
  uint8_t last_counter_ = 0;
  bool seen_ = false;      // a frame has been applied since reset
  bool pending_ = false;   // a frame was applied since the previous command()
  uint32_t age_ticks_ = 0; // ticks since the last applied frame
};

}  // namespace twip::app
