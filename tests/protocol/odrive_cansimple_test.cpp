#include <doctest/doctest.h>

#include <cmath>

#include "firmware/protocol/odrive_cansimple.hpp"
#include "tests/protocol/frame_bytes.hpp"

using namespace twip::protocol;
using namespace twip::protocol::odrive;
using twip::hal::CanFrame;
using twip::test::frame;
using twip::test::hex;

TEST_CASE("CANSimple ids are node_id << 5 | cmd_id") {
  // GIVEN the example of ODrive's protocol page: node 1, command 0x0C -> 0x2C
  CHECK(frame_id(1, static_cast<Cmd>(0x0C)) == 0x2C);
  CHECK(frame_id(2, Cmd::kHeartbeat) == 0x041);
  CHECK(node_of(0x04E) == 2);
  CHECK(cmd_of(0x04E) == 0x0E);
}

TEST_CASE("Set_Input_Torque 2.5 Nm to node 1 is id 0x02E, bytes 00 00 20 40 padded to ODrive's 8") {
  const CanFrame f = encode(1, SetInputTorque{2.5f});
  CHECK(f.id == 0x02E);
  CHECK_FALSE(f.extended);
  CHECK_FALSE(f.remote);
  CHECK(hex(f) == "00 00 20 40 00 00 00 00");
  const auto d = decode_set_input_torque(f, 1);
  REQUIRE(d.ok());
  CHECK(d.value.torque_nm == 2.5f);
}

TEST_CASE("the master -> driver commands match hand-built frames") {
  // Set_Axis_State CLOSED_LOOP_CONTROL (8) to node 1
  CHECK(encode(1, SetAxisState{AxisState::kClosedLoopControl}) == frame(0x027, {0x08, 0, 0, 0, 0, 0, 0, 0}));
  // Set_Controller_Mode TORQUE_CONTROL (1), PASSTHROUGH (1) to node 2
  CHECK(encode(2, SetControllerMode{ControlMode::kTorque, InputMode::kPassthrough}) ==
        frame(0x04B, {0x01, 0, 0, 0, 0x01, 0, 0, 0}));
  // Estop to node 1 has no payload
  CHECK(encode(1, Estop{}) == frame(0x022, {}));
  // a remote request for the encoder estimates of node 1 asks for 8 bytes
  const CanFrame rtr = encode_request(1, Cmd::kGetEncoderEstimates);
  CHECK(rtr.id == 0x029);
  CHECK(rtr.remote);
  CHECK(rtr.dlc == 8);
  CHECK(is_request(rtr, 1, Cmd::kGetEncoderEstimates, Generation::k06));
  CHECK_FALSE(is_request(rtr, 2, Cmd::kGetEncoderEstimates, Generation::k06));
}

TEST_CASE("the driver -> master messages decode from hand-built frames") {
  SUBCASE("0.6 heartbeat: axis error 0x100, CLOSED_LOOP_CONTROL, procedure busy, trajectory done") {
    const CanFrame f = frame(0x041, {0x00, 0x01, 0x00, 0x00, 0x08, 0x01, 0x01, 0x00});
    const auto d = decode_heartbeat(f, 2, Generation::k06);
    REQUIRE(d.ok());
    CHECK(d.value.axis_error == 0x100u);
    CHECK(d.value.axis_state == AxisState::kClosedLoopControl);
    CHECK(d.value.procedure_result == 1);
    CHECK(d.value.trajectory_done);
    CHECK(encode(2, d.value, Generation::k06) == f);
  }
  SUBCASE("0.5 heartbeat: IDLE, encoder error flag, trajectory done (bit 63)") {
    const CanFrame f = frame(0x041, {0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01, 0x80});
    const auto d = decode_heartbeat(f, 2, Generation::k05);
    REQUIRE(d.ok());
    CHECK(d.value.axis_state == AxisState::kIdle);
    CHECK_FALSE(d.value.motor_error);
    CHECK(d.value.encoder_error);
    CHECK_FALSE(d.value.controller_error);
    CHECK(d.value.trajectory_done);
    CHECK(encode(2, d.value, Generation::k05) == f);
  }
  SUBCASE("encoder estimates: 1.5 turns, -2 turns/s") {
    const CanFrame f = frame(0x029, {0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0xC0});
    const auto d = decode_encoder_estimates(f, 1);
    REQUIRE(d.ok());
    CHECK(d.value.pos_turns == 1.5f);
    CHECK(d.value.vel_turns_per_s == -2.0f);
    CHECK(encode(1, d.value) == f);
  }
  SUBCASE("encoder count: shadow -2, 4096 in CPR") {
    const CanFrame f = frame(0x04A, {0xFE, 0xFF, 0xFF, 0xFF, 0x00, 0x10, 0x00, 0x00});
    const auto d = decode_encoder_count(f, 2);
    REQUIRE(d.ok());
    CHECK(d.value.shadow_count == -2);
    CHECK(d.value.count_in_cpr == 4096);
    CHECK(encode(2, d.value) == f);
  }
}

TEST_CASE("decoders reject frames that are not the expected message") {
  constexpr Generation g = Generation::k06;
  const CanFrame hb = encode(1, Heartbeat{.axis_state = AxisState::kIdle}, g);
  SUBCASE("another node's id") { CHECK(decode_heartbeat(hb, 2, g).error == DecodeError::kWrongId); }
  SUBCASE("the same id in the extended format") {
    CanFrame f = hb;
    f.extended = true;
    CHECK(decode_heartbeat(f, 1, g).error == DecodeError::kWrongId);
  }
  SUBCASE("a heartbeat one byte short") {
    CanFrame f = hb;
    f.dlc = 7;
    CHECK(decode_heartbeat(f, 1, g).error == DecodeError::kWrongLength);
  }
  SUBCASE("a dlc beyond 8 is rejected, never read") {
    CanFrame f = encode(1, SetInputTorque{1.0f});
    f.dlc = 9;
    CHECK(decode_set_input_torque(f, 1).error == DecodeError::kWrongLength);
  }
  SUBCASE("a torque command shorter than its float") {
    CanFrame f = encode(1, SetInputTorque{1.0f});
    f.dlc = 3;
    CHECK(decode_set_input_torque(f, 1).error == DecodeError::kWrongLength);
  }
  SUBCASE("a remote request where data is expected") {
    CHECK(decode_encoder_estimates(encode_request(1, Cmd::kGetEncoderEstimates), 1).error ==
          DecodeError::kRemoteFrame);
  }
  SUBCASE("an axis state the protocol does not define") {
    CHECK(decode_heartbeat(frame(0x021, {0, 0, 0, 0, 15, 0, 0, 0}), 1, g).error == DecodeError::kBadValue);
    CHECK(decode_set_axis_state(frame(0x027, {0x00, 0x01, 0, 0}), 1).error == DecodeError::kBadValue);
    CHECK(decode_set_controller_mode(frame(0x02B, {4, 0, 0, 0, 1, 0, 0, 0}), 1).error ==
          DecodeError::kBadValue);
  }
  SUBCASE("NaN torque and infinite estimates") {
    CHECK(decode_set_input_torque(frame(0x02E, {0x00, 0x00, 0xC0, 0x7F}), 1).error ==
          DecodeError::kNonFinite);
    CHECK(decode_encoder_estimates(frame(0x029, {0, 0, 0, 0, 0x00, 0x00, 0x80, 0x7F}), 1).error ==
          DecodeError::kNonFinite);
  }
}

TEST_CASE("commands are accepted at any length that holds their fields, as the driver reads only those") {
  // GIVEN a tool that sends Set_Input_Torque as its bare float (4 bytes)
  const CanFrame f = frame(0x02E, {0x00, 0x00, 0x20, 0x40});
  const auto d = decode_set_input_torque(f, 1);
  REQUIRE(d.ok());
  CHECK(d.value.torque_nm == 2.5f);
}
