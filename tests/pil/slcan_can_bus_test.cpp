#include <doctest/doctest.h>

#include <deque>
#include <string>

#include "platform/stm32f4/slcan_can_bus.hpp"

using namespace twip;

namespace {

// A serial port whose receive side is a scripted byte queue; every poll of the clock
// advances it by 1 us, so a timeout ends after a known number of polls.
struct FakePort {
  std::string written;
  std::deque<uint8_t> incoming;
  size_t accept_limit = SIZE_MAX;
  size_t write(const char* bytes, size_t n) {
    const size_t k = n < accept_limit ? n : accept_limit;
    written.append(bytes, k);
    return k;
  }
  bool read_byte(uint8_t& byte) {
    if (incoming.empty()) return false;
    byte = incoming.front();
    incoming.pop_front();
    return true;
  }
  void idle() {}
  void feed(const std::string& s) { incoming.insert(incoming.end(), s.begin(), s.end()); }
};

struct StepClock final : hal::Clock {
  mutable uint64_t t_ns = 0;
  uint64_t now_ns() const override { return t_ns += 1000; }
};

}  // namespace

TEST_CASE("an SLCAN bus sends each frame as one line") {
  FakePort port;
  StepClock clock;
  stm32f4::SlcanCanBus<FakePort> bus(port, clock);
  hal::CanFrame f;
  f.id = 0x02E;
  f.dlc = 4;
  f.data = {0x00, 0x00, 0x80, 0x3F};
  CHECK(bus.send(f) == hal::CanResult::kOk);
  CHECK(port.written == "t02E40000803F\r");
  WHEN("the frame cannot be encoded or the port takes only part of the line") {
    f.dlc = 9;
    CHECK(bus.send(f) == hal::CanResult::kError);
    f.dlc = 1;
    port.accept_limit = 3;
    CHECK(bus.send(f) == hal::CanResult::kTxFull);
    THEN("both are counted as failed sends") { CHECK(bus.error_status().tx_failed == 2); }
  }
}

TEST_CASE("an SLCAN bus receives frames, skips replies and counts bad lines") {
  FakePort port;
  StepClock clock;
  stm32f4::SlcanCanBus<FakePort> bus(port, clock);
  port.feed("z\r\rt12G0\r\at0801AA\r");
  hal::CanFrame f;
  REQUIRE(bus.receive(f, 0) == hal::CanResult::kOk);
  CHECK(f.id == 0x080);
  CHECK(f.dlc == 1);
  CHECK(f.data[0] == 0xAA);
  const hal::CanErrorStatus s = bus.error_status();
  CHECK(s.rx_dropped == 1);    // t12G0
  CHECK(s.error_frames == 1);  // the BEL
  THEN("with nothing left it times out after the requested time") {
    const uint64_t before = clock.t_ns;
    CHECK(bus.receive(f, 50) == hal::CanResult::kTimeout);
    CHECK(clock.t_ns - before >= 50000);
    CHECK(clock.t_ns - before <= 52000);
  }
}

TEST_CASE("an SLCAN bus assembles a line that arrives across several receive calls") {
  FakePort port;
  StepClock clock;
  stm32f4::SlcanCanBus<FakePort> bus(port, clock);
  hal::CanFrame f;
  port.feed("t12");
  CHECK(bus.receive(f, 0) == hal::CanResult::kTimeout);
  port.feed("30\r");
  REQUIRE(bus.receive(f, 0) == hal::CanResult::kOk);
  CHECK(f.id == 0x123);
  CHECK(f.dlc == 0);
}

TEST_CASE("an SLCAN bus opens an adapter's channel as Linux's slcan does and closes it at the end") {
  FakePort port;
  StepClock clock;
  stm32f4::SlcanCanBus<FakePort> bus(port, clock);
  CHECK(bus.open(1000000) == hal::CanResult::kOk);
  CHECK(port.written == "C\rS8\rO\r");
  CHECK(bus.close() == hal::CanResult::kOk);
  CHECK(port.written == "C\rS8\rO\rC\r");
  CHECK(bus.open(123456) == hal::CanResult::kError);  // no S code: nothing sent
  CHECK(port.written == "C\rS8\rO\rC\r");
}

TEST_CASE("an SLCAN bus takes timestamped frames and skips an adapter's replies and status lines") {
  FakePort port;
  StepClock clock;
  stm32f4::SlcanCanBus<FakePort> bus(port, clock);
  port.feed("\r\rV1013\rF00\rt02E40000803F1234\rz\r\aT1FFFFFFF8AABBCCDDEEFF0011EA5F\r");
  hal::CanFrame f;
  REQUIRE(bus.receive(f, 100) == hal::CanResult::kOk);
  CHECK(f.id == 0x02E);
  CHECK(f.data[3] == 0x3F);
  REQUIRE(bus.receive(f, 100) == hal::CanResult::kOk);
  CHECK(f.extended);
  CHECK(f.data[7] == 0x11);
  CHECK(bus.error_status().rx_dropped == 0);
  CHECK(bus.error_status().error_frames == 1);  // the BEL
}
