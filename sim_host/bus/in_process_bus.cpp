#include "sim_host/bus/in_process_bus.hpp"

namespace twip::sim {

InProcessBus::InProcessBus() {
  plant_.peer_ = &firmware_;
  firmware_.peer_ = &plant_;
}

bool InProcessBus::End::push(const hal::CanFrame& frame) {
  if (count_ == kQueueCapacity) {
    ++status_.rx_dropped;
    return false;
  }
  queue_[(head_ + count_) % kQueueCapacity] = frame;
  ++count_;
  return true;
}

hal::CanResult InProcessBus::End::send(const hal::CanFrame& frame) {
  if (frame.dlc > hal::kCanMaxDlc) {
    ++status_.tx_failed;
    return hal::CanResult::kError;
  }
  peer_->push(frame);  // a full receiver drops and counts it, as a CAN controller's FIFO does
  return hal::CanResult::kOk;
}

hal::CanResult InProcessBus::End::receive(hal::CanFrame& frame, uint32_t) {
  if (count_ == 0 && on_empty_ && !running_peer_) {
    running_peer_ = true;
    on_empty_();
    running_peer_ = false;
  }
  if (count_ == 0) return hal::CanResult::kTimeout;
  frame = queue_[head_];
  head_ = (head_ + 1) % kQueueCapacity;
  --count_;
  return hal::CanResult::kOk;
}

}  // namespace twip::sim
