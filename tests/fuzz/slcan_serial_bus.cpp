// The SLCAN serial bus (platform/linux slcan: URLs, whose parser is the board's
// SlcanCanBus over the tty's byte port): the input is what the adapter sends. Properties:
// receive() hands on exactly the frames that the line reader and decode_line find in the
// same bytes (the bus adds, drops and reorders nothing), in order; every line that is
// neither a frame nor a skipped reply is counted in rx_dropped; a BEL counts as an error
// frame; and once the bytes are used up receive() times out instead of waiting for more.
#include <vector>

#include "firmware/protocol/slcan_codec.hpp"
#include "fuzz_input.hpp"
#include "platform/stm32f4/slcan_can_bus.hpp"
#include "platform/stm32f4/slcan_line_reader.hpp"

using namespace twip;

namespace {

class BytePort {
 public:
  BytePort(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  size_t write(const char*, size_t n) { return n; }
  bool read_byte(uint8_t& byte) {
    if (pos_ >= size_) return false;
    byte = data_[pos_++];
    return true;
  }
  void idle() {}
  bool used_up() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// Every call moves 1 ms on: a receive with a timeout returns after it.
struct StepClock final : hal::Clock {
  uint64_t now_ns() const override { return t_ns += 1000000u; }
  mutable uint64_t t_ns = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // What the codec alone finds in the bytes.
  std::vector<hal::CanFrame> expected;
  uint32_t bad_lines = 0, error_replies = 0;
  slcan::LineReader reader;
  for (size_t i = 0; i < size; ++i) {
    if (!reader.push(data[i])) continue;
    const slcan::DecodedLine d = slcan::decode_line(reader.line(), reader.size());
    if (!d.ok()) {
      ++bad_lines;
    } else if (d.kind == slcan::LineKind::kFrame) {
      expected.push_back(d.frame);
    } else if (d.kind == slcan::LineKind::kError) {
      ++error_replies;
    }
  }

  BytePort port(data, size);
  StepClock clock;
  stm32f4::SlcanCanBus<BytePort> bus(port, clock);
  size_t got = 0;
  hal::CanFrame frame;
  for (;;) {
    const hal::CanResult r = bus.receive(frame, 2000);
    if (r == hal::CanResult::kTimeout) break;
    TWIP_FUZZ_CHECK(r == hal::CanResult::kOk);
    TWIP_FUZZ_CHECK(got < expected.size());
    TWIP_FUZZ_CHECK(frame == expected[got]);
    TWIP_FUZZ_CHECK(frame.dlc <= hal::kCanMaxDlc);
    ++got;
  }
  TWIP_FUZZ_CHECK(port.used_up());
  TWIP_FUZZ_CHECK(got == expected.size());
  const hal::CanErrorStatus s = bus.error_status();
  TWIP_FUZZ_CHECK(s.rx_dropped == bad_lines + reader.dropped());
  TWIP_FUZZ_CHECK(s.error_frames == error_replies);
  return 0;
}
