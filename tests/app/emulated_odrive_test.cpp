// The plant's emulated ODrive drivers (sim_host/bus/plant_bus_node) per firmware generation,
// against the firmware's CanSimpleMotors on an in-process loopback bus: the cyclic frames
// each generation sends, requests answered with the cyclic frames' values, Estop latching
// ESTOP_REQUESTED, and a firmware set to the other generation refusing the drivers.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "firmware/app/firmware_app.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "platform/linux/loopback_can_bus.hpp"
#include "sim_host/bus/plant_bus_node.hpp"

using namespace twip;
namespace od = twip::protocol::odrive;

namespace {

sim::PlantBusNode::Params node_params(od::Generation g) {
  sim::PlantBusNode::Params p;
  p.motors.generation = g;
  p.heartbeat_every_ticks = 1;
  return p;
}

SensorFrame moving_frame(int32_t count) {
  SensorFrame f;
  for (auto& w : f.wheel) {
    w.count = count;
    w.velocity_radps = 1.5f;
    w.fresh = true;
  }
  return f;
}

std::vector<hal::CanFrame> drain(hal::CanBus& port) {
  std::vector<hal::CanFrame> got;
  hal::CanFrame f;
  while (port.receive(f, 0) == hal::CanResult::kOk) got.push_back(f);
  return got;
}

const hal::CanFrame* find(const std::vector<hal::CanFrame>& frames, uint32_t id) {
  for (const auto& f : frames)
    if (f.id == id && !f.remote) return &f;
  return nullptr;
}

}  // namespace

TEST_CASE("GIVEN each ODrive generation WHEN the plant publishes a tick THEN it sends that generation's cyclic frames") {
  for (od::Generation g : {od::Generation::k05, od::Generation::k06}) {
    CAPTURE(std::string(od::generation_name(g)));
    platform::LoopbackHub hub;
    auto plant_port = hub.connect("plant");
    auto probe = hub.connect("probe");
    sim::PlantBusNode node(*plant_port, node_params(g), sim::BusFaults{}, 1);
    node.publish(0, moving_frame(12345), false);
    const auto frames = drain(*probe);
    const hal::CanFrame* est = find(frames, od::frame_id(1, od::Cmd::kGetEncoderEstimates));
    const hal::CanFrame* cnt = find(frames, od::frame_id(1, od::Cmd::kGetEncoderCount));
    const hal::CanFrame* hb = find(frames, od::frame_id(1, od::Cmd::kHeartbeat));
    REQUIRE(est != nullptr);
    REQUIRE(hb != nullptr);
    CHECK(od::decode_encoder_estimates(*est, 1).value.pos_turns == 12345.0f / 8192.0f);
    CHECK(od::decode_heartbeat(*hb, 1, g).ok());
    CHECK((cnt != nullptr) == (g == od::Generation::k05));
  }
}

TEST_CASE("GIVEN a published tick WHEN a Get_* request arrives THEN the reply carries the values of the cyclic frame") {
  for (od::Generation g : {od::Generation::k05, od::Generation::k06}) {
    CAPTURE(std::string(od::generation_name(g)));
    platform::LoopbackHub hub;
    auto plant_port = hub.connect("plant");
    auto master = hub.connect("master");
    sim::PlantBusNode node(*plant_port, node_params(g), sim::BusFaults{}, 1);
    node.publish(0, moving_frame(-7777), false);
    const auto cyclic = drain(*master);
    std::vector<od::Cmd> asked{od::Cmd::kGetEncoderEstimates};
    if (g == od::Generation::k05) asked.push_back(od::Cmd::kGetEncoderCount);
    for (od::Cmd cmd : asked) {
      for (od::RequestForm form : {od::RequestForm::kRemote, od::RequestForm::kZeroLength}) {
        CAPTURE(static_cast<int>(cmd));
        CAPTURE(static_cast<int>(form));
        master->send(od::encode_request(2, cmd, form));
        node.drain();
        const auto reply = drain(*master);
        const bool answers = form == od::RequestForm::kRemote || g == od::Generation::k06;
        REQUIRE(reply.size() == (answers ? 1u : 0u));
        if (answers) CHECK(reply[0] == *find(cyclic, od::frame_id(2, cmd)));
      }
    }
    // 0.5 ignores a zero-length frame on a Get_ id: it is counted, not answered
    CHECK(node.counters().malformed_frames == (g == od::Generation::k05 ? 2u : 0u));
  }
}

TEST_CASE("GIVEN an armed driver WHEN Estop arrives THEN it latches ESTOP_REQUESTED, goes idle and reports it in the heartbeat") {
  for (od::Generation g : {od::Generation::k05, od::Generation::k06}) {
    CAPTURE(std::string(od::generation_name(g)));
    platform::LoopbackHub hub;
    auto plant_port = hub.connect("plant");
    auto fw_port = hub.connect("fw");
    sim::PlantBusNode node(*plant_port, node_params(g), sim::BusFaults{}, 1);
    app::CanSimpleMotorsParams params;
    params.generation = g;
    app::CanSimpleMotors<hal::CanBus> motors(*fw_port, params);
    motors.arm();
    node.drain();
    REQUIRE(node.armed());
    fw_port->send(od::encode(1, od::Estop{}));
    node.drain();
    CHECK(node.axis_error(kLeftWheel) == od::estop_error(g));
    CHECK(node.axis_error(kRightWheel) == 0u);
    CHECK_FALSE(node.armed());
    node.publish(0, moving_frame(0), false);
    const auto samples = motors.read();
    CHECK(samples[kLeftWheel].driver_fault);
    CHECK_FALSE(samples[kRightWheel].driver_fault);
    CHECK_FALSE(motors.layout_refused(kLeftWheel).refused);
  }
}

TEST_CASE("GIVEN drivers of one generation WHEN the firmware is set to the other THEN it refuses them and never closes the loop") {
  for (od::Generation g : {od::Generation::k05, od::Generation::k06}) {
    CAPTURE(std::string(od::generation_name(g)));
    const od::Generation other = g == od::Generation::k05 ? od::Generation::k06 : od::Generation::k05;
    platform::LoopbackHub hub;
    auto plant_port = hub.connect("plant");
    auto fw_port = hub.connect("fw");
    sim::PlantBusNode node(*plant_port, node_params(g), sim::BusFaults{}, 1);
    app::FirmwareAppParams params;
    params.motors.generation = other;
    app::FirmwareApp fw(*fw_port, params);
    fw.start();
    node.drain();
    for (uint32_t k = 0; k < 20; ++k) {
      node.publish(k, moving_frame(static_cast<int32_t>(k)), true);
      uint32_t tick = 0;
      REQUIRE(fw.wait_sync(0, tick) == app::SyncWait::kSync);
      fw.step(hal::LoopTiming{}, false);
      node.drain();
    }
    CHECK(fw.motors().layout_refused(kLeftWheel).refused);
    CHECK(fw.motors().layout_refused(kRightWheel).refused);
    CHECK_FALSE(fw.drivers_closed_loop());
  }
}
