#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/nmt_frame.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "firmware/protocol/sync_frame.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "tests/protocol/dbc_parser.hpp"

using namespace twip;
using namespace twip::protocol;
using twip::test::DbcMessage;

namespace {

// A frame from a codec and the physical value every one of its signals should show.
struct Sample {
  hal::CanFrame frame;
  std::map<std::string, double> expected;
};

std::map<uint32_t, DbcMessage> load_dbc() {
  std::ifstream in("firmware/protocol/twip.dbc");
  REQUIRE_MESSAGE(in.good(), "cannot open firmware/protocol/twip.dbc (run from the repo root)");
  return twip::test::parse_dbc(in);
}

std::vector<Sample> odrive_samples(uint8_t node) {
  using namespace odrive;
  std::vector<Sample> v;
  v.push_back({encode(node,
                      Heartbeat{.axis_error = 0x00000100u, .axis_state = AxisState::kClosedLoopControl,
                                .procedure_result = 3, .trajectory_done = true},
                      Generation::k06),
               {{"Axis_Error", 256}, {"Axis_State", 8}, {"Procedure_Result", 3}, {"Trajectory_Done", 1}}});
  v.push_back({encode(node, Estop{}), {}});
  v.push_back({encode(node, Version{2, 4, 4, 58, 0, 6, 10, 1}),
               {{"Protocol_Version", 2}, {"Hw_Version_Major", 4}, {"Hw_Version_Minor", 4}, {"Hw_Version_Variant", 58},
                {"Fw_Version_Major", 0}, {"Fw_Version_Minor", 6}, {"Fw_Version_Revision", 10},
                {"Fw_Version_Unreleased", 1}}});
  v.push_back({encode(node, SetAxisState{AxisState::kIdle}), {{"Axis_Requested_State", 1}}});
  v.push_back({encode(node, EncoderEstimates{-12.25f, 3.5f}), {{"Pos_Estimate", -12.25}, {"Vel_Estimate", 3.5}}});
  v.push_back({encode(node, EncoderCount{-123456, 4000}), {{"Shadow_Count", -123456}, {"Count_In_Cpr", 4000}}});
  v.push_back({encode(node, SetControllerMode{ControlMode::kTorque, InputMode::kPassthrough}),
               {{"Control_Mode", 1}, {"Input_Mode", 1}}});
  v.push_back({encode(node, SetInputTorque{-7.75f}), {{"Input_Torque", -7.75}}});
  return v;
}

std::vector<Sample> all_samples() {
  std::vector<Sample> v = odrive_samples(kLeftMotorNodeId);
  for (auto& s : odrive_samples(kRightMotorNodeId)) v.push_back(s);

  v.push_back({encode_sync(Sync{4000000000u}), {{"Tick", 4000000000.0}}});
  // checksum from the Python reference implementation (see drive_command_test.cpp)
  v.push_back({encode_drive_command(DriveCommand{-2.0f, 3.0f, OperatorRequest::kEstop, 15}),
               {{"Speed_Target", -2.0}, {"Yaw_Rate_Target", 3.0}, {"Request", 3}, {"Counter", 15}, {"Checksum", 0xF0}}});

  ImuRaw imu;
  imu.gyro = {-32768, 123, 32767};
  imu.accel = {5460, -1, 0};
  imu.sequence = 65000;
  v.push_back({encode_imu_gyro(imu),
               {{"Gyro_X", gyro_from_raw(-32768)}, {"Gyro_Y", gyro_from_raw(123)},
                {"Gyro_Z", gyro_from_raw(32767)}, {"Sequence", 65000}}});
  v.push_back({encode_imu_accel(imu),
               {{"Accel_X", accel_from_raw(5460)}, {"Accel_Y", accel_from_raw(-1)},
                {"Accel_Z", 0.0}, {"Sequence", 65000}}});

  ControlOutput out;
  out.telemetry.mode = Mode::kFault;
  out.telemetry.fault = FaultCode::kMotorDriver;
  out.telemetry.theta_b_rad = -0.2345f;
  out.telemetry.alpha_hat_rad = 0.5f;
  out.telemetry.theta_b_ref_rad = 0.0123f;
  out.telemetry.tau_cmd_nm = -37.5f;
  out.telemetry.saturated = true;
  out.actuator.torque_nm = {-18.75f, 19.0f};
  out.actuator.enable = false;
  v.push_back({encode_telemetry_state(out),
               {{"Mode", 3}, {"Fault", 6}, {"Theta_B", -0.2345}, {"Alpha_Hat", 0.5}, {"Theta_B_Ref", 0.0123}}});
  v.push_back({encode_telemetry_torque(out),
               {{"Torque_Left", -18.75}, {"Torque_Right", 19.0}, {"Tau_Cmd", -37.5}, {"Enable", 0},
                {"Saturated", 1}}});
  v.push_back({encode_telemetry_timing(hal::LoopTiming{1001, 17, 250, 2}),
               {{"Period", 1001}, {"Wake_Latency", 17}, {"Compute", 250}, {"Overruns", 2}}});
  out.telemetry.pos_ref_m = 12.5f;
  out.telemetry.vel_ref_mps = -0.375f;
  v.push_back({encode_trace_reference(out), {{"Pos_Ref", 12.5}, {"Vel_Ref", -0.375}}});
  v.push_back({encode_trace_estimate(out), {{"Theta_B_Ref", 0.0123f}, {"Alpha_Hat", 0.5}}});
  out.telemetry.pos_m = 3.25f;
  out.telemetry.vel_mps = 0.3f;
  v.push_back({encode_trace_position(out), {{"Pos", 3.25}, {"Vel", 0.3f}}});
  out.telemetry.yaw_rate_ref_radps = 0.5f;
  out.telemetry.yaw_rate_radps = -0.125f;
  v.push_back({encode_trace_yaw(out), {{"Yaw_Rate_Ref", 0.5}, {"Yaw_Rate", -0.125}}});
  v.push_back({encode_nmt(Nmt{NmtCommand::kStop, 0}), {{"Nmt_Command", 2}, {"Nmt_Node", 0}}});
  v.push_back({encode_trace_command(out),
               {{"Tau_Cmd", -37.5}, {"Mode", 3}, {"Fault", 6}, {"Enable", 0}, {"Saturated", 1}, {"Tracking_Hold", 0}}});
  out.telemetry.mode = Mode::kBalance;
  out.telemetry.fault = FaultCode::kNone;
  out.telemetry.tracking_hold = true;
  out.actuator.enable = true;
  v.push_back({encode_trace_command(out),
               {{"Tau_Cmd", -37.5}, {"Mode", 2}, {"Fault", 0}, {"Enable", 1}, {"Saturated", 1}, {"Tracking_Hold", 1}}});
  TelemetryStatus st;
  st.heading_rad = -1.25f;
  st.yaw_rate_radps = 0.5f;
  st.yaw_rate_ref_radps = -2.75f;
  st.arm_ready = true;
  st.link_fresh = true;
  st.config_error = 2;
  st.config_source = 2;
  st.params_unapplied = true;
  v.push_back({encode_telemetry_status(st),
               {{"Heading", -1.25}, {"Yaw_Rate", 0.5}, {"Yaw_Rate_Ref", -2.75}, {"Disarming", 0}, {"Arm_Ready", 1},
                {"Link_Fresh", 1}, {"Config_Invalid", 1}, {"Config_Source", 2}, {"Params_Unapplied", 1},
                {"Config_Error", 2}, {"Tracking_Hold", 0}}});
  st.tracking_hold = true;
  st.arm_ready = false;
  v.push_back({encode_telemetry_status(st),
               {{"Heading", -1.25}, {"Yaw_Rate", 0.5}, {"Yaw_Rate_Ref", -2.75}, {"Disarming", 0}, {"Arm_Ready", 0},
                {"Link_Fresh", 1}, {"Config_Invalid", 1}, {"Config_Source", 2}, {"Params_Unapplied", 1},
                {"Config_Error", 2}, {"Tracking_Hold", 1}}});
  v.push_back({encode_param_request(ParamRequest{ParamOp::kSet, 200, 513, -31.5f}),
               {{"Op", 3}, {"Seq", 200}, {"Index", 513}, {"Value", -31.5}}});
  v.push_back({encode_param_response(ParamResponse{ParamOp::kCommit, ParamReason::kConfigInvalid, 7, 40, 0.25f}),
               {{"Op", 4}, {"Reason", 7}, {"Seq", 7}, {"Index", 40}, {"Value", 0.25}}});
  v.push_back({encode_telemetry_link(TelemetryLink{70000, 3, 513, 7, 300}),
               {{"Bad_Checksum", 65535}, {"Out_Of_Range", 3}, {"Bad_Format", 513}, {"Repeated_Counter", 7},
                {"Skipped_Counter", 255}}});
  return v;
}

}  // namespace

TEST_CASE("every codec frame is in the DBC with its id, length and every signal's scaling") {
  // GIVEN the DBC as a standard CAN tool would read it
  const auto dbc = load_dbc();
  for (const Sample& s : all_samples()) {
    CAPTURE(s.frame.id);
    const auto it = dbc.find(s.frame.id);
    REQUIRE_MESSAGE(it != dbc.end(), "frame id missing from twip.dbc");
    const DbcMessage& msg = it->second;
    CAPTURE(msg.name);
    // THEN the DBC length is the codec's length
    CHECK(msg.dlc == s.frame.dlc);
    // AND the DBC lists exactly the signals the codec fills
    std::set<std::string> dbc_names, codec_names;
    for (const auto& sig : msg.signals) dbc_names.insert(sig.name);
    for (const auto& [name, value] : s.expected) codec_names.insert(name);
    CHECK(dbc_names == codec_names);
    // AND decoding the codec's bytes with the DBC gives back each physical value to half an LSB
    for (const auto& [name, value] : s.expected) {
      const auto* sig = msg.find(name);
      if (sig == nullptr) continue;
      CAPTURE(name);
      const double tolerance = 0.5 * sig->factor + 1e-6 * std::fabs(value);
      CHECK(std::fabs(twip::test::dbc_value(*sig, s.frame) - value) <= tolerance);
    }
  }
}

TEST_CASE("the DBC holds no frame that the codecs do not produce") {
  const auto dbc = load_dbc();
  std::set<uint32_t> produced;
  for (const Sample& s : all_samples()) produced.insert(s.frame.id);
  for (const auto& [id, msg] : dbc) {
    CAPTURE(msg.name);
    CHECK(produced.count(id) == 1);
  }
}

TEST_CASE("the DBC scale factors are the codecs' LSBs, in the project's units") {
  const auto dbc = load_dbc();
  const auto factor = [&](uint32_t id, const char* name) {
    const auto* sig = dbc.at(id).find(name);
    REQUIRE(sig != nullptr);
    return sig->factor;
  };
  CHECK(factor(kImuGyroId, "Gyro_Y") == doctest::Approx(kGyroLsbRadps).epsilon(1e-7));
  CHECK(factor(kImuAccelId, "Accel_Z") == doctest::Approx(kAccelLsbMps2).epsilon(1e-7));
  CHECK(factor(kTelemetryStateId, "Theta_B") == doctest::Approx(kTelemetryAngleLsbRad).epsilon(1e-7));
  CHECK(factor(kTelemetryTorqueId, "Torque_Left") == doctest::Approx(kTelemetryWheelTorqueLsbNm).epsilon(1e-7));
  CHECK(factor(kTelemetryTorqueId, "Tau_Cmd") == doctest::Approx(kTelemetryPlanarTorqueLsbNm).epsilon(1e-7));
  CHECK(factor(kTelemetryStatusId, "Heading") == doctest::Approx(kTelemetryAngleLsbRad).epsilon(1e-7));
  CHECK(factor(kTelemetryStatusId, "Yaw_Rate") == doctest::Approx(kTelemetryYawRateLsbRadps).epsilon(1e-7));
  CHECK(dbc.at(kTelemetryStatusId).find("Yaw_Rate")->unit == "rad/s");
  CHECK(factor(kDriveCommandId, "Speed_Target") == doctest::Approx(kDriveSpeedLsbMps).epsilon(1e-7));
  CHECK(factor(kDriveCommandId, "Yaw_Rate_Target") == doctest::Approx(kDriveYawRateLsbRadps).epsilon(1e-7));
  CHECK(dbc.at(kDriveCommandId).find("Speed_Target")->unit == "m/s");
  CHECK(dbc.at(kDriveCommandId).find("Yaw_Rate_Target")->unit == "rad/s");
  CHECK(dbc.at(kImuGyroId).find("Gyro_X")->unit == "rad/s");
  CHECK(dbc.at(kImuAccelId).find("Accel_X")->unit == "m/s^2");
  CHECK(dbc.at(kTelemetryStateId).find("Alpha_Hat")->unit == "rad");
  CHECK(dbc.at(odrive::frame_id(kLeftMotorNodeId, odrive::Cmd::kSetInputTorque)).find("Input_Torque")->unit == "Nm");
  CHECK(dbc.at(odrive::frame_id(kRightMotorNodeId, odrive::Cmd::kGetEncoderEstimates)).find("Vel_Estimate")->unit == "rev/s");
  CHECK(dbc.at(odrive::frame_id(kLeftMotorNodeId, odrive::Cmd::kGetEncoderEstimates)).find("Pos_Estimate")->is_float);
}
