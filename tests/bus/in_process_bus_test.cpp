#include <doctest/doctest.h>

#include "sim_host/bus/in_process_bus.hpp"

using twip::hal::CanFrame;
using twip::hal::CanResult;
using twip::sim::InProcessBus;

namespace {
CanFrame frame(uint32_t id) {
  CanFrame f;
  f.id = id;
  f.dlc = 1;
  f.data[0] = static_cast<uint8_t>(id);
  return f;
}
}  // namespace

TEST_CASE("what one end sends the other receives, in order, and never itself") {
  InProcessBus bus;
  CHECK(bus.plant().send(frame(1)) == CanResult::kOk);
  CHECK(bus.plant().send(frame(2)) == CanResult::kOk);
  CanFrame got;
  CHECK(bus.plant().receive(got, 0) == CanResult::kTimeout);
  REQUIRE(bus.firmware().receive(got, 0) == CanResult::kOk);
  CHECK(got == frame(1));
  REQUIRE(bus.firmware().receive(got, 1000000) == CanResult::kOk);
  CHECK(got == frame(2));
  // AND an empty queue answers at once, whatever the timeout
  CHECK(bus.firmware().receive(got, 1000000) == CanResult::kTimeout);
}

TEST_CASE("an end waiting on an empty queue lets the other node run first, without re-entering it") {
  InProcessBus bus;
  int runs = 0;
  bus.plant().on_empty([&] {
    ++runs;
    CanFrame nested;
    // the firmware's own wait inside the hook must not run the hook again
    CHECK(bus.plant().receive(nested, 0) == CanResult::kTimeout);
    bus.firmware().send(frame(7));
  });
  CanFrame got;
  REQUIRE(bus.plant().receive(got, 0) == CanResult::kOk);
  CHECK(got == frame(7));
  CHECK(runs == 1);
}

TEST_CASE("a full queue drops and counts, a bad dlc is refused") {
  InProcessBus bus;
  for (size_t i = 0; i < InProcessBus::kQueueCapacity + 3; ++i) bus.plant().send(frame(static_cast<uint32_t>(i)));
  CHECK(bus.firmware().error_status().rx_dropped == 3);
  CanFrame got;
  size_t n = 0;
  while (bus.firmware().receive(got, 0) == CanResult::kOk) {
    CHECK(got.id == n);  // the first kQueueCapacity frames, in order
    ++n;
  }
  CHECK(n == InProcessBus::kQueueCapacity);
  CanFrame bad = frame(1);
  bad.dlc = 9;
  CHECK(bus.plant().send(bad) == CanResult::kError);
  CHECK(bus.plant().error_status().tx_failed == 1);
}
