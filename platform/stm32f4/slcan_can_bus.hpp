#pragma once
// A hal::CanBus over a serial byte stream in SLCAN framing (firmware/protocol/slcan_codec.hpp):
// the PIL image's bus (platform/qemu-netduinoplus2, USART1 to the host plant), and the shape of a
// board talking to a USB-CAN adapter. Templated on the port, like CanSimpleMotors on its
// bus, so that the tick's calls are direct and a fake port tests it on the host.
//   Port::write(const char* bytes, size_t n) -> size_t   bytes accepted (blocking is fine)
//   Port::read_byte(uint8_t& byte) -> bool               one received byte, if any
//   Port::idle()                                         nothing to read: wait a little for a
//                                                        byte (may return at once; bounded)
// Lines that do not decode are counted in rx_dropped; "accepted"/"queued" replies and status
// lines are skipped; an adapter's error reply (BEL) counts as an error frame. A USB-CAN
// adapter needs open() before frames and close() at the end (the PIL link, which has no
// adapter, needs neither).

#include <cstddef>
#include <cstdint>

#include "firmware/protocol/slcan_codec.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "platform/stm32f4/slcan_line_reader.hpp"

namespace twip::stm32f4 {

template <typename Port>
class SlcanCanBus final : public hal::CanBus {
 public:
  SlcanCanBus(Port& port, const hal::Clock& clock) : port_(port), clock_(clock) {}

  // The adapter's channel at `bitrate` (bit/s), as Linux's slcan opens it: C, S<n>, O.
  // kError for a rate with no S code; kTxFull if the port refused the bytes.
  hal::CanResult open(uint32_t bitrate) {
    const slcan::Line rate = slcan::encode_bitrate(bitrate);
    if (rate.size == 0) return hal::CanResult::kError;
    for (const slcan::Line& line : {slcan::encode_close(), rate, slcan::encode_open()}) {
      if (port_.write(line.bytes.data(), line.size) != line.size) return hal::CanResult::kTxFull;
    }
    return hal::CanResult::kOk;
  }
  // Closes the channel (C).
  hal::CanResult close() {
    const slcan::Line line = slcan::encode_close();
    return port_.write(line.bytes.data(), line.size) == line.size ? hal::CanResult::kOk : hal::CanResult::kTxFull;
  }

  hal::CanResult send(const hal::CanFrame& frame) override {
    const slcan::Line line = slcan::encode_frame(frame);
    if (line.size == 0) {
      ++status_.tx_failed;
      return hal::CanResult::kError;
    }
    if (port_.write(line.bytes.data(), line.size) != line.size) {
      ++status_.tx_failed;
      return hal::CanResult::kTxFull;
    }
    return hal::CanResult::kOk;
  }

  hal::CanResult receive(hal::CanFrame& frame, uint32_t timeout_us) override {
    const uint64_t start_ns = clock_.now_ns();
    const uint64_t timeout_ns = uint64_t{timeout_us} * 1000u;
    for (;;) {
      uint8_t byte = 0;
      while (port_.read_byte(byte)) {
        if (!reader_.push(byte)) continue;
        if (take_line(frame)) return hal::CanResult::kOk;
      }
      if (clock_.now_ns() - start_ns >= timeout_ns) return hal::CanResult::kTimeout;
      port_.idle();
    }
  }

  hal::CanErrorStatus error_status() const override {
    hal::CanErrorStatus s = status_;
    s.rx_dropped += reader_.dropped();
    return s;
  }

 private:
  // True when the completed line is a frame (now in `frame`).
  bool take_line(hal::CanFrame& frame) {
    const slcan::DecodedLine d = slcan::decode_line(reader_.line(), reader_.size());
    if (!d.ok()) {
      ++status_.rx_dropped;
      return false;
    }
    if (d.kind == slcan::LineKind::kError) ++status_.error_frames;
    if (d.kind != slcan::LineKind::kFrame) return false;
    frame = d.frame;
    return true;
  }

  Port& port_;
  const hal::Clock& clock_;
  slcan::LineReader reader_;
  hal::CanErrorStatus status_;
};

}  // namespace twip::stm32f4
