// Conformance of the CANSimple codecs with ODrive's published message definitions, per
// firmware generation. The table below is written from the sources, not from our codec:
// every row names where its facts come from. A generic little-endian ("Intel", @1) bit
// packer builds the frame each definition describes; our encoder must produce exactly that
// frame and our decoder must read back every signal.
//
// Sources (read with the search tool, repository + path):
//   [DBC05]  odriverobotics/ODrive tools/odrive-cansimple.dbc (VERSION "0.5.6")
//   [CS05]   odriverobotics/ODrive Firmware/communication/can/can_simple.cpp (0.5.x)
//   [DOC05]  odriverobotics/ODrive docs/can-protocol.rst (cyclic messages as of 0.5.4)
//   [MSG06]  odriverobotics/ODriveArduino src/can_simple_messages.hpp (generated from the
//            0.6 DBC definitions)
//   [ENUM06] odriverobotics/ODriveArduino src/ODriveEnums.h (0.6 enums)
//   [VAL05]  the 0.5.6 DBC's value table for Axis_Error as rendered by the odrive_can
//            documentation (gitlab.io roxautomation "Odrive cansimple interface", generated
//            from odrive-cansimple-0.5.6.dbc): ESTOP_REQUESTED = 16384
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "firmware/protocol/odrive_cansimple.hpp"

using namespace twip;
using namespace twip::protocol::odrive;

namespace {

enum class Type : uint8_t { kUnsigned, kSigned, kFloat };

struct SignalFact {
  const char* name;
  uint8_t start_bit;  // Intel (little-endian) start bit, as in the DBC's "start|len@1"
  uint8_t bits;
  Type type;
  double sample;      // a value to put through the signal (raw == physical: ODrive's scale is 1)
};

using Values = std::map<std::string, double>;

struct MessageFact {
  Generation generation;
  uint8_t cmd;
  const char* name;
  uint8_t length;  // bytes
  std::vector<SignalFact> signals;
  const char* source;
  std::function<hal::CanFrame(uint8_t node, const Values&)> encode;
  std::function<protocol::Decoded<Values>(const hal::CanFrame&, uint8_t node)> decode;
};

// The frame a definition describes, built bit by bit (independent of byte_codec.hpp).
hal::CanFrame pack(const MessageFact& m, uint8_t node, const Values& v) {
  hal::CanFrame f;
  f.id = static_cast<uint32_t>(node) << 5 | m.cmd;
  f.dlc = m.length;
  for (const SignalFact& s : m.signals) {
    uint64_t raw = 0;
    const double x = v.at(s.name);
    if (s.type == Type::kFloat) {
      raw = std::bit_cast<uint32_t>(static_cast<float>(x));
    } else if (s.type == Type::kSigned) {
      raw = static_cast<uint64_t>(static_cast<int64_t>(x));
    } else {
      raw = static_cast<uint64_t>(x);
    }
    for (uint8_t b = 0; b < s.bits; ++b) {
      const unsigned bit = s.start_bit + b;
      if ((raw >> b) & 1u) f.data[bit / 8] = static_cast<uint8_t>(f.data[bit / 8] | (1u << (bit % 8)));
    }
  }
  return f;
}

Values samples(const MessageFact& m) {
  Values v;
  for (const SignalFact& s : m.signals) v[s.name] = s.sample;
  return v;
}

template <typename T, typename F>
protocol::Decoded<Values> as_values(const protocol::Decoded<T>& d, F fields) {
  if (!d.ok()) return {Values{}, d.error};
  return {fields(d.value), protocol::DecodeError::kNone};
}

std::vector<MessageFact> facts() {
  using G = Generation;
  const auto hb_encode = [](G g) {
    return [g](uint8_t node, const Values& v) {
      Heartbeat hb;
      hb.axis_error = static_cast<uint32_t>(v.at("Axis_Error"));
      hb.axis_state = static_cast<AxisState>(v.at("Axis_State"));
      if (g == G::k06) {
        hb.procedure_result = static_cast<uint8_t>(v.at("Procedure_Result"));
      } else {
        hb.motor_error = v.at("Motor_Error_Flag") != 0;
        hb.encoder_error = v.at("Encoder_Error_Flag") != 0;
        hb.controller_error = v.at("Controller_Error_Flag") != 0;
      }
      hb.trajectory_done = v.at("Trajectory_Done_Flag") != 0;
      return encode(node, hb, g);
    };
  };
  const auto hb_decode = [](G g) {
    return [g](const hal::CanFrame& f, uint8_t node) {
      return as_values(decode_heartbeat(f, node, g), [g](const Heartbeat& hb) {
        Values v{{"Axis_Error", static_cast<double>(hb.axis_error)},
                 {"Axis_State", static_cast<double>(hb.axis_state)},
                 {"Trajectory_Done_Flag", hb.trajectory_done ? 1.0 : 0.0}};
        if (g == G::k06) {
          v["Procedure_Result"] = static_cast<double>(hb.procedure_result);
        } else {
          v["Motor_Error_Flag"] = hb.motor_error ? 1.0 : 0.0;
          v["Encoder_Error_Flag"] = hb.encoder_error ? 1.0 : 0.0;
          v["Controller_Error_Flag"] = hb.controller_error ? 1.0 : 0.0;
        }
        return v;
      });
    };
  };
  const auto estop_encode = [](uint8_t node, const Values&) { return encode(node, Estop{}); };
  const auto estop_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_estop(f, node), [](const Estop&) { return Values{}; });
  };
  const auto state_encode = [](uint8_t node, const Values& v) {
    return encode(node, SetAxisState{static_cast<AxisState>(v.at("Axis_Requested_State"))});
  };
  const auto state_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_set_axis_state(f, node), [](const SetAxisState& m) {
      return Values{{"Axis_Requested_State", static_cast<double>(m.requested)}};
    });
  };
  const auto est_encode = [](uint8_t node, const Values& v) {
    return encode(node, EncoderEstimates{static_cast<float>(v.at("Pos_Estimate")), static_cast<float>(v.at("Vel_Estimate"))});
  };
  const auto est_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_encoder_estimates(f, node), [](const EncoderEstimates& m) {
      return Values{{"Pos_Estimate", static_cast<double>(m.pos_turns)}, {"Vel_Estimate", static_cast<double>(m.vel_turns_per_s)}};
    });
  };
  const auto count_encode = [](uint8_t node, const Values& v) {
    return encode(node, EncoderCount{static_cast<int32_t>(v.at("Shadow_Count")), static_cast<int32_t>(v.at("Count_in_CPR"))});
  };
  const auto count_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_encoder_count(f, node), [](const EncoderCount& m) {
      return Values{{"Shadow_Count", static_cast<double>(m.shadow_count)}, {"Count_in_CPR", static_cast<double>(m.count_in_cpr)}};
    });
  };
  const auto mode_encode = [](uint8_t node, const Values& v) {
    return encode(node, SetControllerMode{static_cast<ControlMode>(v.at("Control_Mode")),
                                          static_cast<InputMode>(v.at("Input_Mode"))});
  };
  const auto mode_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_set_controller_mode(f, node), [](const SetControllerMode& m) {
      return Values{{"Control_Mode", static_cast<double>(m.control_mode)}, {"Input_Mode", static_cast<double>(m.input_mode)}};
    });
  };
  const auto torque_encode = [](uint8_t node, const Values& v) {
    return encode(node, SetInputTorque{static_cast<float>(v.at("Input_Torque"))});
  };
  const auto torque_decode = [](const hal::CanFrame& f, uint8_t node) {
    return as_values(decode_set_input_torque(f, node),
                     [](const SetInputTorque& m) { return Values{{"Input_Torque", static_cast<double>(m.torque_nm)}}; });
  };

  // Samples: AxisState CLOSED_LOOP_CONTROL = 8, IDLE = 1; ControlMode TORQUE_CONTROL = 1;
  // InputMode PASSTHROUGH = 1 ([ENUM06]; the same numbers in 0.5's enums, as [DBC05]'s
  // users and our DBC's value tables use them).
  std::vector<MessageFact> v;
  v.push_back({G::k05, 0x01, "Heartbeat", 8,
               {{"Axis_Error", 0, 32, Type::kUnsigned, 0x00004000},
                {"Axis_State", 32, 8, Type::kUnsigned, 8},
                {"Motor_Error_Flag", 40, 1, Type::kUnsigned, 1},
                {"Encoder_Error_Flag", 48, 1, Type::kUnsigned, 1},
                {"Controller_Error_Flag", 56, 1, Type::kUnsigned, 1},
                {"Trajectory_Done_Flag", 63, 1, Type::kUnsigned, 1}},
               "[DBC05] BO_ 1 Axis0_Heartbeat: 8; [CS05] send_heartbeat (trajectory done << 7 in byte 7)",
               hb_encode(G::k05), hb_decode(G::k05)});
  v.push_back({G::k06, 0x01, "Heartbeat", 8,
               {{"Axis_Error", 0, 32, Type::kUnsigned, 0x02000000},
                {"Axis_State", 32, 8, Type::kUnsigned, 8},
                {"Procedure_Result", 40, 8, Type::kUnsigned, 13},
                {"Trajectory_Done_Flag", 48, 1, Type::kUnsigned, 1}},
               "[MSG06] Heartbeat_msg_t (msg_length 8)", hb_encode(G::k06), hb_decode(G::k06)});
  v.push_back({G::k05, 0x02, "Estop", 0, {}, "[CS05] estop_callback reads no payload ([DBC05] lists no 0x02)",
               estop_encode, estop_decode});
  v.push_back({G::k06, 0x02, "Estop", 0, {}, "[MSG06] Estop_msg_t (msg_length 0)", estop_encode, estop_decode});
  for (G g : {G::k05, G::k06}) {
    const char* src05 = "[DBC05] BO_ 7 Axis0_Set_Axis_State: 8, Axis_Requested_State 0|32";
    v.push_back({g, 0x07, "Set_Axis_State", 8, {{"Axis_Requested_State", 0, 32, Type::kUnsigned, 8}},
                 g == G::k05 ? src05 : "[MSG06] Set_Axis_State_msg_t (msg_length 8, uint32 at 0)", state_encode,
                 state_decode});
    v.push_back({g, 0x09, "Get_Encoder_Estimates", 8,
                 {{"Pos_Estimate", 0, 32, Type::kFloat, -12.375}, {"Vel_Estimate", 32, 32, Type::kFloat, 3.5}},
                 g == G::k05 ? "[DBC05] BO_ 9: 8, rev at 0|32, rev/s at 32|32; [CS05] can_setSignal<float>"
                             : "[MSG06] Get_Encoder_Estimates_msg_t (float at 0 and 32)",
                 est_encode, est_decode});
    v.push_back({g, 0x0B, "Set_Controller_Mode", 8,
                 {{"Control_Mode", 0, 32, Type::kUnsigned, 1}, {"Input_Mode", 32, 32, Type::kUnsigned, 1}},
                 g == G::k05 ? "[DBC05] BO_ 11: 8, Control_Mode 0|32, Input_Mode 32|32"
                             : "[MSG06] Set_Controller_Mode_msg_t (uint32 at 0 and 32)",
                 mode_encode, mode_decode});
    v.push_back({g, 0x0E, "Set_Input_Torque", 8, {{"Input_Torque", 0, 32, Type::kFloat, -7.75}},
                 g == G::k05 ? "[DBC05] BO_ 14 Axis0_Set_Input_Torque: 8, Nm at 0|32; [CS05] getSignal<float>"
                             : "[MSG06] Set_Input_Torque_msg_t (msg_length 8, float at 0)",
                 torque_encode, torque_decode});
  }
  v.push_back({G::k05, 0x0A, "Get_Encoder_Count", 8,
               {{"Shadow_Count", 0, 32, Type::kSigned, -123456}, {"Count_in_CPR", 32, 32, Type::kSigned, 4000}},
               "[DBC05] BO_ 10: 8, counts at 0|32 and 32|32; [CS05] can_setSignal<int32_t>", count_encode,
               count_decode});
  return v;
}

}  // namespace

TEST_CASE("every CANSimple encoder produces the frame ODrive's published definition describes, per generation") {
  constexpr uint8_t kNode = 2;
  for (const MessageFact& m : facts()) {
    CAPTURE(m.name);
    CAPTURE(generation_name(m.generation));
    CAPTURE(m.source);
    const Values v = samples(m);
    const hal::CanFrame published = pack(m, kNode, v);
    const hal::CanFrame ours = m.encode(kNode, v);
    CHECK(ours.id == published.id);
    CHECK(static_cast<int>(ours.dlc) == static_cast<int>(m.length));
    CHECK_FALSE(ours.remote);
    CHECK(ours == published);
  }
}

TEST_CASE("every CANSimple decoder reads each signal of the published definition, per generation") {
  constexpr uint8_t kNode = 1;
  for (const MessageFact& m : facts()) {
    CAPTURE(m.name);
    CAPTURE(generation_name(m.generation));
    CAPTURE(m.source);
    const Values v = samples(m);
    const auto d = m.decode(pack(m, kNode, v), kNode);
    REQUIRE(d.ok());
    CHECK(d.value == v);
  }
}

TEST_CASE("the generations differ where the sources say they do") {
  SUBCASE("Get_Encoder_Count (0x0A) exists in 0.5 only ([MSG06] jumps from 0x009 to 0x00B)") {
    CHECK(has_message(Generation::k05, Cmd::kGetEncoderCount));
    CHECK_FALSE(has_message(Generation::k06, Cmd::kGetEncoderCount));
    CHECK(has_message(Generation::k06, Cmd::kGetEncoderEstimates));
  }
  SUBCASE("Estop latches ESTOP_REQUESTED: 0x4000 on 0.5 ([VAL05], [CS05]), 0x02000000 on 0.6 ([ENUM06])") {
    CHECK(estop_error(Generation::k05) == 16384u);
    CHECK(estop_error(Generation::k06) == 0x02000000u);
  }
  SUBCASE("a request is a remote frame on both ([CS05]: if (msg.rtr)); 0.6 also takes a zero-length frame (issue 11)") {
    const hal::CanFrame rtr = encode_request(1, Cmd::kGetEncoderEstimates);
    const hal::CanFrame empty = encode_request(1, Cmd::kGetEncoderEstimates, RequestForm::kZeroLength);
    CHECK(rtr.remote);
    CHECK_FALSE(empty.remote);
    CHECK(empty.dlc == 0);
    CHECK(is_request(rtr, 1, Cmd::kGetEncoderEstimates, Generation::k05));
    CHECK(is_request(rtr, 1, Cmd::kGetEncoderEstimates, Generation::k06));
    CHECK_FALSE(is_request(empty, 1, Cmd::kGetEncoderEstimates, Generation::k05));
    CHECK(is_request(empty, 1, Cmd::kGetEncoderEstimates, Generation::k06));
    CHECK_FALSE(is_request(encode_request(1, Cmd::kGetEncoderCount), 1, Cmd::kGetEncoderCount, Generation::k06));
  }
  SUBCASE("each heartbeat decoder refuses the other generation's layout (its reserved bits set)") {
    // 0.5 with trajectory done: byte 7 = 0x80, a reserved bit in 0.6
    const hal::CanFrame beat05 =
        encode(1, Heartbeat{.axis_state = AxisState::kIdle, .trajectory_done = true}, Generation::k05);
    CHECK(decode_heartbeat(beat05, 1, Generation::k06).error == protocol::DecodeError::kBadValue);
    // 0.6 with procedure result 3 (DISARMED): byte 5 = 3, beyond 0.5's one flag bit
    const hal::CanFrame beat06 =
        encode(1, Heartbeat{.axis_state = AxisState::kIdle, .procedure_result = 3}, Generation::k06);
    CHECK(decode_heartbeat(beat06, 1, Generation::k05).error == protocol::DecodeError::kBadValue);
    // 0.6 procedure results end at NOT_CONVERGING = 15 ([ENUM06] ProcedureResult)
    hal::CanFrame beyond = beat06;
    beyond.data[5] = 16;
    CHECK(decode_heartbeat(beyond, 1, Generation::k06).error == protocol::DecodeError::kBadValue);
  }
}
