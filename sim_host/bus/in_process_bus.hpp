#pragma once
// Two nodes on one in-process wire, for the single-threaded in-process run (twip-sim): what
// one end sends the other receives, in order, as on a CAN bus with two nodes. No
// allocation after construction and no locks, so a tick's dozen frames cost nanoseconds.
// receive() never blocks: when an end finds its queue empty it first lets the other node
// run (its `on_empty` hook) until that node waits too, which is how the firmware's tick
// runs inside the plant's wait for its torques, exactly where a lockstep peer would.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "hal/can_bus.hpp"

namespace twip::sim {

class InProcessBus {
 public:
  // Frames one end may hold unread; more in one tick is a runaway sender, counted as dropped.
  static constexpr size_t kQueueCapacity = 256;

  class End final : public hal::CanBus {
   public:
    hal::CanResult send(const hal::CanFrame& frame) override;
    // kOk, or kTimeout at once when nothing is queued after the peer has run: in process
    // no frame can arrive later, so `timeout_us` is not waited.
    hal::CanResult receive(hal::CanFrame& frame, uint32_t timeout_us) override;
    hal::CanErrorStatus error_status() const override { return status_; }
    // What runs when this end waits on an empty queue (the other node's work).
    void on_empty(std::function<void()> run) { on_empty_ = std::move(run); }

   private:
    friend class InProcessBus;
    End() = default;
    bool push(const hal::CanFrame& frame);

    End* peer_ = nullptr;
    std::array<hal::CanFrame, kQueueCapacity> queue_{};
    size_t head_ = 0;
    size_t count_ = 0;
    hal::CanErrorStatus status_{};
    std::function<void()> on_empty_;
    bool running_peer_ = false;  // the hook is running: a nested wait must not re-enter it
  };

  InProcessBus();
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  End& plant() { return plant_; }
  End& firmware() { return firmware_; }

 private:
  End plant_;
  End firmware_;
};

}  // namespace twip::sim
