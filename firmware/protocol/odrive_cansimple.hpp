#pragma once
// ODrive "CAN Simple": the motor drivers' protocol, from ODrive's published definitions
// (the sources per fact: tests/protocol/odrive_conformance_test.cpp and
// firmware/protocol/README.md). 11-bit id = node_id << 5 | cmd_id; multi-byte fields
// little-endian; floats IEEE 754 binary32. Every message the firmware sends or takes is 8
// bytes as ODrive's DBC declares it, except Estop (0). Decoders of master -> driver commands
// accept any length that holds their fields, as the driver reads only those.
//
// Two firmware generations differ on the bus (Generation): the heartbeat's bytes 5-7, which
// message carries the position (0.5: Get_Encoder_Count 0x0A exists; 0.6: only the
// Get_Encoder_Estimates position), the Estop error bit and the request forms a driver answers.

#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"

namespace twip::protocol::odrive {

// The ODrive firmware generation on the bus: 0.5.x (ODrive v3.x) or 0.6.x (Pro, S1, Micro).
enum class Generation : uint8_t { k05 = 5, k06 = 6 };
const char* generation_name(Generation g);  // "0.5" / "0.6"

enum class Cmd : uint8_t {
  kGetVersion = 0x00,           // driver -> master on request; 0.6 only (0.5 reserves 0x00 for CANopen NMT)
  kHeartbeat = 0x01,            // driver -> master, cyclic
  kEstop = 0x02,                // master -> driver, no payload
  kSetAxisState = 0x07,         // master -> driver
  kGetEncoderEstimates = 0x09,  // driver -> master, cyclic or on RTR
  kGetEncoderCount = 0x0A,      // driver -> master, cyclic or on request; 0.5 only
  kSetControllerMode = 0x0B,    // master -> driver
  kSetInputTorque = 0x0E,       // master -> driver
};

inline constexpr uint8_t kMaxNodeId = 0x3F;

constexpr uint32_t frame_id(uint8_t node_id, Cmd cmd) {
  return (static_cast<uint32_t>(node_id & kMaxNodeId) << 5) | static_cast<uint32_t>(cmd);
}
constexpr uint8_t node_of(uint32_t id) { return static_cast<uint8_t>((id >> 5) & kMaxNodeId); }
constexpr uint8_t cmd_of(uint32_t id) { return static_cast<uint8_t>(id & 0x1Fu); }

enum class AxisState : uint8_t {
  kUndefined = 0,
  kIdle = 1,
  kStartupSequence = 2,
  kFullCalibrationSequence = 3,
  kMotorCalibration = 4,
  kSensorlessControl = 5,
  kEncoderIndexSearch = 6,
  kEncoderOffsetCalibration = 7,
  kClosedLoopControl = 8,
  kLockinSpin = 9,
  kEncoderDirFind = 10,
  kHoming = 11,
  kEncoderHallPolarityCalibration = 12,
  kEncoderHallPhaseCalibration = 13,
  kAnticoggingCalibration = 14,
};
inline constexpr uint32_t kMaxAxisState = 14;

enum class ControlMode : uint8_t { kVoltage = 0, kTorque = 1, kVelocity = 2, kPosition = 3 };
inline constexpr uint32_t kMaxControlMode = 3;

enum class InputMode : uint8_t {
  kInactive = 0,
  kPassthrough = 1,
  kVelRamp = 2,
  kPosFilter = 3,
  kMixChannels = 4,
  kTrapTraj = 5,
  kTorqueRamp = 6,
  kMirror = 7,
  kTuning = 8,
};
inline constexpr uint32_t kMaxInputMode = 8;

inline constexpr uint8_t kMaxProcedureResult = 15;  // 0.6 ProcedureResult: SUCCESS 0 .. NOT_CONVERGING 15

// The axis error bit a driver latches on Estop (and then drops the axis to idle).
inline constexpr uint32_t kEstopRequested05 = 0x00004000u;  // 0.5 AXIS_ERROR_ESTOP_REQUESTED
inline constexpr uint32_t kEstopRequested06 = 0x02000000u;  // 0.6 ODriveError ESTOP_REQUESTED
constexpr uint32_t estop_error(Generation g) {
  return g == Generation::k05 ? kEstopRequested05 : kEstopRequested06;
}

// Whether the generation defines the message at all (0x0A is gone in 0.6).
constexpr bool has_message(Generation g, Cmd cmd) {
  if (cmd == Cmd::kGetEncoderCount) return g == Generation::k05;
  if (cmd == Cmd::kGetVersion) return g == Generation::k06;
  return true;
}

// 0x001, 8 bytes. Bytes 0-4 are the same in both generations; the rest:
//   0.6: byte 5 procedure result, bit 48 trajectory done, bits 49-63 reserved (0)
//   0.5: bit 40 motor error, bit 48 encoder error, bit 56 controller error, bit 63 trajectory done
// A reserved bit set is the other generation's layout (or an unknown one): kBadValue.
struct Heartbeat {
  uint32_t axis_error = 0;   // bytes 0-3: axis error bit field, 0 = no error
  AxisState axis_state = AxisState::kUndefined;  // byte 4
  uint8_t procedure_result = 0;                  // 0.6 byte 5: 0 = success (0 on 0.5)
  bool motor_error = false;                      // 0.5 bit 40 (false on 0.6)
  bool encoder_error = false;                    // 0.5 bit 48 (false on 0.6)
  bool controller_error = false;                 // 0.5 bit 56 (false on 0.6)
  bool trajectory_done = false;                  // 0.6 bit 48, 0.5 bit 63
};
struct Version {             // 0x000, 8 bytes, one u8 each (0.6)
  uint8_t protocol_version = 0;
  uint8_t hw_major = 0, hw_minor = 0, hw_variant = 0;
  uint8_t fw_major = 0, fw_minor = 0, fw_revision = 0, fw_unreleased = 0;
};
struct Estop {};             // 0x002, 0 bytes
struct SetAxisState {        // 0x007, 8 bytes (state u32, then 4 unused)
  AxisState requested = AxisState::kIdle;
};
struct EncoderEstimates {         // 0x009, 8 bytes
  float pos_turns = 0.0f;         // bytes 0-3: motor position, turns
  float vel_turns_per_s = 0.0f;   // bytes 4-7: motor velocity, turns/s
};
struct EncoderCount {             // 0x00A, 8 bytes
  int32_t shadow_count = 0;       // bytes 0-3: multi-turn encoder counts
  int32_t count_in_cpr = 0;       // bytes 4-7: counts within one motor turn
};
struct SetControllerMode {        // 0x00B, 8 bytes
  ControlMode control_mode = ControlMode::kTorque;
  InputMode input_mode = InputMode::kPassthrough;
};
struct SetInputTorque {           // 0x00E, 8 bytes (torque f32, then 4 unused)
  float torque_nm = 0.0f;         // motor torque, Nm
};

hal::CanFrame encode(uint8_t node_id, const Heartbeat& msg, Generation g);
hal::CanFrame encode(uint8_t node_id, const Version& msg);
hal::CanFrame encode(uint8_t node_id, const Estop& msg);
hal::CanFrame encode(uint8_t node_id, const SetAxisState& msg);
hal::CanFrame encode(uint8_t node_id, const EncoderEstimates& msg);
hal::CanFrame encode(uint8_t node_id, const EncoderCount& msg);
hal::CanFrame encode(uint8_t node_id, const SetControllerMode& msg);
hal::CanFrame encode(uint8_t node_id, const SetInputTorque& msg);
// A request for a driver -> master message (asks the driver to send it now): a remote
// frame (both generations answer it) or a zero-length data frame (0.6 only).
enum class RequestForm : uint8_t { kRemote = 0, kZeroLength = 1 };
hal::CanFrame encode_request(uint8_t node_id, Cmd cmd, RequestForm form = RequestForm::kRemote);
// Whether a driver of generation `g` answers `frame` as a request for `cmd`.
bool is_request(const hal::CanFrame& frame, uint8_t node_id, Cmd cmd, Generation g);

Decoded<Heartbeat> decode_heartbeat(const hal::CanFrame& frame, uint8_t node_id, Generation g);
Decoded<Version> decode_version(const hal::CanFrame& frame, uint8_t node_id);
Decoded<Estop> decode_estop(const hal::CanFrame& frame, uint8_t node_id);
Decoded<SetAxisState> decode_set_axis_state(const hal::CanFrame& frame, uint8_t node_id);
Decoded<EncoderEstimates> decode_encoder_estimates(const hal::CanFrame& frame, uint8_t node_id);
Decoded<EncoderCount> decode_encoder_count(const hal::CanFrame& frame, uint8_t node_id);
Decoded<SetControllerMode> decode_set_controller_mode(const hal::CanFrame& frame, uint8_t node_id);
Decoded<SetInputTorque> decode_set_input_torque(const hal::CanFrame& frame, uint8_t node_id);

}  // namespace twip::protocol::odrive
