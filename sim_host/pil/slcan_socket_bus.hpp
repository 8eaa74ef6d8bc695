#pragma once
// The host end of the PIL link: a hal::CanBus over a UNIX stream socket in SLCAN framing
// (firmware/protocol/slcan_codec.hpp), connected to QEMU's `-chardev socket,server=on`
// behind the image's USART1. Lines that do not decode are counted in rx_dropped.

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"
#include "platform/stm32f4/slcan_line_reader.hpp"

namespace twip::sim {

class SlcanSocketBus final : public hal::CanBus {
 public:
  // Connects to `path`, retrying while the server is not up yet for up to `timeout_ms`;
  // throws std::runtime_error with a one-line reason.
  SlcanSocketBus(const std::string& path, int timeout_ms);
  ~SlcanSocketBus();
  SlcanSocketBus(const SlcanSocketBus&) = delete;
  SlcanSocketBus& operator=(const SlcanSocketBus&) = delete;

  hal::CanResult send(const hal::CanFrame& frame) override;
  hal::CanResult receive(hal::CanFrame& frame, uint32_t timeout_us) override;
  hal::CanErrorStatus error_status() const override;

 private:
  // A frame from the bytes already read, if they complete one.
  bool take_buffered(hal::CanFrame& frame);

  int fd_ = -1;
  slcan::LineReader reader_;
  std::vector<uint8_t> rx_;  // read from the socket, not yet pushed through reader_
  size_t rx_pos_ = 0;
  bool peer_closed_ = false;
  hal::CanErrorStatus status_;
};

}  // namespace twip::sim
