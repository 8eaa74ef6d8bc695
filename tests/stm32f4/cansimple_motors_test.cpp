// The CANSimple wheel-motor adapter over a fake hal::CanBus.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "firmware/protocol/odrive_cansimple.hpp"
#include "platform/stm32f4/cansimple_motors.hpp"

using namespace twip;
using namespace twip::stm32f4;
namespace od = twip::protocol::odrive;

namespace {

struct FakeBus final : hal::CanBus {
  std::vector<hal::CanFrame> sent, inbox;
  hal::CanResult send(const hal::CanFrame& f) override {
    sent.push_back(f);
    return hal::CanResult::kOk;
  }
  hal::CanResult receive(hal::CanFrame& f, uint32_t) override {
    if (inbox.empty()) return hal::CanResult::kTimeout;
    f = inbox.front();
    inbox.erase(inbox.begin());
    return hal::CanResult::kOk;
  }
  hal::CanErrorStatus error_status() const override { return {}; }
};

}  // namespace

TEST_CASE("GIVEN no heartbeat yet WHEN read THEN both drivers are faulted; a heartbeat clears it until it goes stale") {
  FakeBus bus;
  CanSimpleMotorsParams p;
  p.heartbeat_timeout_s = 0.003f;  // 3 ticks at 1 kHz
  CanSimpleMotors<FakeBus> m(bus, p);
  auto s = m.read();
  CHECK(s[0].driver_fault);
  CHECK(s[1].driver_fault);
  bus.inbox.push_back(od::encode(1, od::Heartbeat{.axis_state = od::AxisState::kClosedLoopControl}, od::Generation::k06));
  s = m.read();
  CHECK_FALSE(s[0].driver_fault);
  CHECK(s[1].driver_fault);
  m.read();
  m.read();
  CHECK(m.read()[0].driver_fault);  // 3 ticks without a beat
  bus.inbox.push_back(od::encode(1, od::Heartbeat{.axis_error = 0x40, .axis_state = od::AxisState::kIdle}, od::Generation::k06));
  CHECK(m.read()[0].driver_fault);  // axis error reported
}

TEST_CASE("GIVEN the 0.3 s heartbeat timeout at 1 kHz and at 500 Hz THEN a driver goes missing 0.3 s after its beat at either rate") {
  for (const float dt : {0.001f, 0.002f}) {
    CAPTURE(dt);
    FakeBus bus;
    CanSimpleMotorsParams p;
    p.dt_s = dt;
    REQUIRE(p.validate() == nullptr);
    CanSimpleMotors<FakeBus> m(bus, p);
    CHECK(m.heartbeat_timeout_ticks() == static_cast<uint32_t>(std::lround(0.3f / dt)));
    // WHEN one beat arrives and then none
    bus.inbox.push_back(od::encode(1, od::Heartbeat{.axis_state = od::AxisState::kClosedLoopControl}, od::Generation::k06));
    REQUIRE_FALSE(m.read()[0].driver_fault);
    int ticks = 1;
    while (!m.read()[0].driver_fault && ticks < 1000) ++ticks;
    // THEN the driver is missing 0.3 s of ticks later
    CHECK(static_cast<float>(ticks) * dt == doctest::Approx(0.3f));
  }
  // AND a timeout under half a tick, or no tick at all, is refused by name
  CanSimpleMotorsParams p;
  p.heartbeat_timeout_s = 0.0004f;
  CHECK(std::string(p.validate()) == "heartbeat_timeout_s");
  p = {};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
}

TEST_CASE("GIVEN ODrive 0.5 encoder counts WHEN read THEN counts arrive in the wheel's forward sense and are fresh once") {
  FakeBus bus;
  CanSimpleMotorsParams p;
  p.generation = od::Generation::k05;
  CanSimpleMotors<FakeBus> m(bus, p);
  bus.inbox.push_back(od::encode(2, od::EncoderCount{1000, 0}));  // right motor is mirrored
  bus.inbox.push_back(od::encode(3, od::EncoderCount{5, 0}));     // not ours
  bus.inbox.push_back(od::encode(1, od::EncoderEstimates{0.5f, 2.0f}));  // 0.5: velocity only, not fresh
  auto s = m.read();
  CHECK(s[1].fresh);
  CHECK(s[1].count == -1000);
  CHECK_FALSE(s[0].fresh);
  CHECK(m.unexpected_frames() == 1u);
  CHECK_FALSE(m.read()[1].fresh);
}

TEST_CASE("GIVEN ODrive 0.6 (no Get_Encoder_Count) WHEN the estimates arrive THEN their position is the count, fresh once") {
  FakeBus bus;
  CanSimpleMotors<FakeBus> m(bus, CanSimpleMotorsParams{});  // 0.6 is the default
  // 1000 counts of an 8192-count encoder, mirrored right motor: the wheel sees -1000
  bus.inbox.push_back(od::encode(2, od::EncoderEstimates{1000.0f / 8192.0f, 1.0f}));
  bus.inbox.push_back(od::encode(1, od::EncoderCount{77, 0}));  // a message 0.6 does not have
  auto s = m.read();
  CHECK(s[1].fresh);
  CHECK(s[1].count == -1000);
  CHECK(s[1].velocity_radps == doctest::Approx(-6.283185307).epsilon(1e-6));
  CHECK_FALSE(s[0].fresh);
  CHECK(m.unexpected_frames() == 1u);
  CHECK_FALSE(m.read()[1].fresh);
}

TEST_CASE("GIVEN a heartbeat in the other generation's layout WHEN read THEN that driver is refused for good") {
  FakeBus bus;
  CanSimpleMotorsParams p;
  p.heartbeat_timeout_s = 0.1f;
  SUBCASE("a 0.5 beat (trajectory done at bit 63) on a 0.6 setting") {
    CanSimpleMotors<FakeBus> m(bus, p);
    const od::Heartbeat hb{.axis_state = od::AxisState::kClosedLoopControl, .trajectory_done = true};
    bus.inbox.push_back(od::encode(1, hb, od::Generation::k05));
    bus.inbox.push_back(od::encode(2, hb, od::Generation::k06));
    auto s = m.read();
    CHECK(s[0].driver_fault);
    CHECK_FALSE(s[1].driver_fault);
    CHECK(m.layout_refused(0).refused);
    CHECK(m.layout_refused(0).frame.data[7] == 0x80);
    CHECK_FALSE(m.layout_refused(1).refused);
    // a later beat that fits does not clear the refusal
    bus.inbox.push_back(od::encode(1, hb, od::Generation::k06));
    CHECK(m.read()[0].driver_fault);
    CHECK_FALSE(m.closed_loop());
  }
  SUBCASE("a 0.6 beat with a procedure result on a 0.5 setting") {
    p.generation = od::Generation::k05;
    CanSimpleMotors<FakeBus> m(bus, p);
    bus.inbox.push_back(od::encode(1, od::Heartbeat{.axis_state = od::AxisState::kIdle, .procedure_result = 13},
                                   od::Generation::k06));
    CHECK(m.read()[0].driver_fault);
    CHECK(m.layout_refused(0).refused);
  }
}

TEST_CASE("GIVEN ODrive 0.5 WHEN a heartbeat raises the motor, encoder or controller error flag THEN the driver is faulted") {
  FakeBus bus;
  CanSimpleMotorsParams p;
  p.generation = od::Generation::k05;
  CanSimpleMotors<FakeBus> m(bus, p);
  bus.inbox.push_back(od::encode(1, od::Heartbeat{.axis_state = od::AxisState::kClosedLoopControl}, p.generation));
  CHECK_FALSE(m.read()[0].driver_fault);
  bus.inbox.push_back(
      od::encode(1, od::Heartbeat{.axis_state = od::AxisState::kClosedLoopControl, .encoder_error = true}, p.generation));
  CHECK(m.read()[0].driver_fault);
  CHECK_FALSE(m.layout_refused(0).refused);
}

TEST_CASE("GIVEN a torque command WHEN written THEN each node gets SetInputTorque, zero when disabled") {
  FakeBus bus;
  CanSimpleMotors<FakeBus> m(bus, CanSimpleMotorsParams{});
  ActuatorCommand c;
  c.enable = true;
  c.torque_nm = {2.5f, 2.5f};
  m.write(c);
  REQUIRE(bus.sent.size() == 2);
  const auto left = od::decode_set_input_torque(bus.sent[0], 1);
  const auto right = od::decode_set_input_torque(bus.sent[1], 2);
  REQUIRE(left.ok());
  REQUIRE(right.ok());
  CHECK(left.value.torque_nm == 2.5f);
  CHECK(right.value.torque_nm == -2.5f);
  c.enable = false;
  m.write(c);
  CHECK(od::decode_set_input_torque(bus.sent[2], 1).value.torque_nm == 0.0f);
}

TEST_CASE("GIVEN an encoder estimate finite in turns/s but not in rad/s WHEN accepted THEN it is malformed, counted, and the last rate stays") {
  // Found by fuzz_cansimple_motors (tests/fuzz/crashes/cansimple_motors/): 3e38 turns/s x 2 pi
  // overflowed to inf in the WheelSample handed to the loop.
  FakeBus bus;
  CanSimpleMotors<FakeBus> m(bus, CanSimpleMotorsParams{});
  bus.inbox.push_back(od::encode(1, od::EncoderEstimates{0.0f, 2.0f}));
  bus.inbox.push_back(od::encode(1, od::EncoderCount{100, 100}));
  const float rate = m.read()[0].velocity_radps;
  CHECK(rate == doctest::Approx(2.0 * 2.0 * 3.14159265358979).epsilon(1e-6));
  CHECK(m.accept(od::encode(1, od::EncoderEstimates{0.0f, 3e38f})) == app::FrameUse::kMalformed);
  CHECK(m.malformed_frames() == 1u);
  bus.inbox.push_back(od::encode(1, od::EncoderCount{101, 101}));
  const WheelSample s = m.read()[0];
  CHECK(std::isfinite(s.velocity_radps));
  CHECK(s.velocity_radps == rate);
}
