// Writes the seed corpora of the frame and argument targets: valid frames of every decoder
// made with the encoders, and, from a candump -L log of a lockstep HIL run, the frames the
// run carried. Each input is a file named after its content's hash, so re-running adds only
// what is new. tests/fuzz/make_corpus.sh runs it (and copies the scenario files).
//   fuzz_make_seeds OUT_DIR [CANDUMP_LOG]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/nmt_frame.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/protocol/slcan_codec.hpp"
#include "firmware/protocol/sync_frame.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "fuzz_input.hpp"
#include "platform/linux/cannelloni_codec.hpp"

using namespace twip;
namespace od = twip::protocol::odrive;

namespace {

class Corpus {
 public:
  explicit Corpus(std::filesystem::path dir) : dir_(std::move(dir)) {}
  // At most `cap` inputs per target and prefix from one source (a HIL log repeats itself).
  void add(const std::string& target, const std::string& prefix, const std::string& bytes, size_t cap = 200) {
    auto& seen = seen_[target + "/" + prefix];
    if (seen.size() >= cap || !seen.insert(bytes).second) return;
    uint64_t h = 1469598103934665603ull;  // FNV-1a: stable names across runs
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char name[64];
    std::snprintf(name, sizeof name, "%s-%016llx", prefix.c_str(), static_cast<unsigned long long>(h));
    const auto dir = dir_ / target;
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << bytes;
  }

 private:
  std::filesystem::path dir_;
  std::map<std::string, std::set<std::string>> seen_;
};

// The target(s) whose decoder reads this frame id.
std::vector<std::string> targets_of(const hal::CanFrame& f) {
  if (f.extended) return {};
  switch (f.id) {
    case protocol::kNmtId: return {"nmt_frame"};
    case protocol::kSyncId: return {"sync_frame"};
    case protocol::kImuGyroId:
    case protocol::kImuAccelId: return {"imu_frames"};
    case protocol::kTelemetryStateId:
    case protocol::kTelemetryTorqueId:
    case protocol::kTelemetryTimingId:
    case protocol::kTelemetryStatusId:
    case protocol::kTelemetryLinkId: return {"telemetry_frames"};
    case protocol::kDriveCommandId: return {"drive_command"};
    case protocol::kParamRequestId:
    case protocol::kParamResponseId: return {"param_frames"};
    case protocol::kTraceReferenceId:
    case protocol::kTraceEstimateId:
    case protocol::kTraceCommandId:
    case protocol::kTracePositionId: return {"trace_frames"};
    default: break;
  }
  if (od::node_of(f.id) != 0) return {"odrive_cansimple"};
  return {};
}

// Stateful targets read a tick byte before each frame (bit 7: tick after the frame).
std::string sequence_bytes(const std::vector<hal::CanFrame>& frames, bool tick_each) {
  std::string s;
  for (const hal::CanFrame& f : frames) {
    s.push_back(static_cast<char>(tick_each ? 0x80 : 0x00));
    s += fuzz::frame_bytes(f);
  }
  return s;
}

std::string slcan_stream(const std::vector<hal::CanFrame>& frames) {
  std::string s;
  for (const hal::CanFrame& f : frames) {
    const slcan::Line line = slcan::encode_frame(f);
    s.append(line.bytes.data(), line.size);
  }
  return s;
}

std::string datagram(uint8_t seq, const std::vector<hal::CanFrame>& frames) {
  const std::vector<uint8_t> d = platform::encode_cannelloni(seq, frames);
  return std::string(d.begin(), d.end());
}

void add_frames(Corpus& c, const std::string& prefix, const std::vector<hal::CanFrame>& frames) {
  for (const hal::CanFrame& f : frames) {
    for (const std::string& t : targets_of(f)) c.add(t, prefix, fuzz::frame_bytes(f));
  }
  // Windows of consecutive frames for the stateful receivers, the tunnel and the serial line.
  for (size_t i = 0; i + 8 <= frames.size(); i += 8) {
    const std::vector<hal::CanFrame> w(frames.begin() + static_cast<long>(i), frames.begin() + static_cast<long>(i) + 8);
    c.add("cansimple_motors", prefix, sequence_bytes(w, true), 100);
    c.add("drive_command", prefix + "-seq", sequence_bytes(w, true), 100);
    c.add("imu_frames", prefix + "-seq", sequence_bytes(w, true), 100);
    c.add("cannelloni", prefix, datagram(static_cast<uint8_t>(i), w), 100);
    c.add("slcan", prefix, slcan_stream(w), 100);
  }
}

// "(SECONDS.MICROS) IFACE ID#DATA" or "ID#R[len]"; lines that do not parse are skipped.
std::vector<hal::CanFrame> read_candump(const std::string& path) {
  std::vector<hal::CanFrame> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string stamp, iface, body;
    if (!(ls >> stamp >> iface >> body)) continue;
    const auto hash = body.find('#');
    if (hash == std::string::npos || (hash != 3 && hash != 8)) continue;
    hal::CanFrame f;
    f.extended = hash == 8;
    f.id = static_cast<uint32_t>(std::stoul(body.substr(0, hash), nullptr, 16));
    const std::string data = body.substr(hash + 1);
    if (!data.empty() && data[0] == 'R') {
      f.remote = true;
      f.dlc = data.size() > 1 ? static_cast<uint8_t>(data[1] - '0') : 0;
    } else {
      f.dlc = static_cast<uint8_t>(data.size() / 2);
      if (f.dlc > hal::kCanMaxDlc) continue;
      for (size_t i = 0; i < f.dlc; ++i) f.data[i] = static_cast<uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
    }
    out.push_back(f);
  }
  return out;
}

std::vector<hal::CanFrame> valid_frames() {
  std::vector<hal::CanFrame> v;
  for (uint8_t node : {uint8_t{1}, uint8_t{2}}) {
    v.push_back(od::encode(node, od::Heartbeat{0, od::AxisState::kClosedLoopControl, 0, false, false, false, true}, od::Generation::k06));
    v.push_back(od::encode(node, od::Heartbeat{0x10, od::AxisState::kIdle, 0, true, false, false, false}, od::Generation::k05));
    v.push_back(od::encode(node, od::Estop{}));
    v.push_back(od::encode(node, od::SetAxisState{od::AxisState::kClosedLoopControl}));
    v.push_back(od::encode(node, od::EncoderEstimates{12.5f, -3.25f}));
    v.push_back(od::encode(node, od::EncoderCount{-81920, 4096}));
    v.push_back(od::encode(node, od::SetControllerMode{od::ControlMode::kTorque, od::InputMode::kPassthrough}));
    v.push_back(od::encode(node, od::SetInputTorque{-4.5f}));
    v.push_back(od::encode_request(node, od::Cmd::kGetEncoderCount));
  }
  protocol::ImuRaw imu;
  imu.gyro = {12, -300, 7};
  imu.accel = {100, -20, 4096};
  imu.sequence = 41;
  v.push_back(protocol::encode_imu_gyro(imu));
  v.push_back(protocol::encode_imu_accel(imu));
  v.push_back(protocol::encode_sync(protocol::Sync{123456}));
  v.push_back(protocol::encode_nmt(protocol::Nmt{protocol::NmtCommand::kStop, 0}));
  v.push_back(protocol::encode_nmt(protocol::Nmt{protocol::NmtCommand::kStart, 5}));
  ControlOutput out;
  out.actuator = {{3.25f, -1.5f}, true};
  out.telemetry.mode = Mode::kBalance;
  out.telemetry.theta_b_rad = 0.12f;
  out.telemetry.alpha_hat_rad = -0.3f;
  out.telemetry.theta_b_ref_rad = 0.05f;
  out.telemetry.tau_cmd_nm = 1.75f;
  out.telemetry.pos_m = 1.5f;
  out.telemetry.pos_ref_m = 1.6f;
  out.telemetry.vel_mps = 0.3f;
  out.telemetry.vel_ref_mps = 0.31f;
  v.push_back(protocol::encode_telemetry_state(out));
  v.push_back(protocol::encode_telemetry_torque(out));
  v.push_back(protocol::encode_telemetry_timing(hal::LoopTiming{1000, 12, 80, 3}));
  v.push_back(protocol::encode_trace_reference(out));
  v.push_back(protocol::encode_trace_estimate(out));
  v.push_back(protocol::encode_trace_command(out));
  out.telemetry.tracking_hold = true;
  v.push_back(protocol::encode_trace_command(out));
  out.telemetry.tracking_hold = false;
  v.push_back(protocol::encode_trace_position(out));
  protocol::TelemetryStatus status;
  status.heading_rad = 0.5f;
  status.yaw_rate_radps = -0.1f;
  status.arm_ready = true;
  status.link_fresh = true;
  v.push_back(protocol::encode_telemetry_status(status));
  status.tracking_hold = true;
  v.push_back(protocol::encode_telemetry_status(status));
  status.tracking_hold = false;
  v.push_back(protocol::encode_telemetry_link(protocol::TelemetryLink{1, 2, 3, 4, 5}));
  using protocol::ParamOp;
  using protocol::ParamReason;
  v.push_back(protocol::encode_param_request({ParamOp::kInfo, 1, 0, 0.0f}));
  v.push_back(protocol::encode_param_request({ParamOp::kGet, 2, 3, 0.0f}));
  v.push_back(protocol::encode_param_request({ParamOp::kSet, 3, 1, 31.5f}));
  v.push_back(protocol::encode_param_request({ParamOp::kCommit, 4, 0, 0.0f}));
  v.push_back(protocol::encode_param_request({ParamOp::kSave, 5, 0, 0.0f}));
  v.push_back(protocol::encode_param_request({ParamOp::kReset, 6, 0, 0.0f}));
  v.push_back(protocol::encode_param_response({ParamOp::kInfo, ParamReason::kOk, 1, 43, 4660.0f}));
  v.push_back(protocol::encode_param_response({ParamOp::kSet, ParamReason::kOutOfRange, 3, 1, 30.0f}));
  v.push_back(protocol::encode_param_response({ParamOp::kCommit, ParamReason::kConfigInvalid, 4, 0xFFFF, 0.0f}));
  for (uint8_t k = 0; k < 4; ++k)
    v.push_back(protocol::encode_drive_command(
        protocol::DriveCommand{0.25f * k, -0.5f, k == 1 ? protocol::OperatorRequest::kArm : protocol::OperatorRequest::kNone, k}));
  return v;
}

std::string argv_bytes(const std::vector<std::string>& args) {
  std::string s;
  for (size_t i = 0; i < args.size(); ++i) {
    if (i > 0) s.push_back('\0');
    s += args[i];
  }
  return s;
}

void add_args(Corpus& c) {
  const std::vector<std::vector<std::string>> sim{
      {"--help"}, {"demo"}, {"--no-plots", "--seed", "3", "--out", "o"},
      {"run", "sim_host/scenarios/paper-sine.toml", "--controller", "all", "--torque-limit", "19"},
      {"run", "s.toml", "--controller=lqr", "--duration=5.5"}};
  for (const auto& a : sim) c.add("cli_args", "valid", argv_bytes(a));
  const std::vector<std::vector<std::string>> fw{
      {"--help"}, {"--lockstep", "--scenario", "s.toml", "--bus", "udp:127.0.0.1:0,peer=127.0.0.1:11898"},
      {"--rate", "500", "--controller", "smc-epe", "--duration", "3", "--speed", "0.3", "--no-trace", "--log", "f.csv"},
      {"--priority", "50", "--candump", "c.log"}};
  for (const auto& a : fw) c.add("fw_args", "valid", argv_bytes(a));
  const std::vector<std::vector<std::string>> plant{
      {"--help"}, {"s.toml", "--lockstep", "--log", "run.csv", "--candump", "p.log"},
      {"--scenario", "s.toml", "--seed", "7", "--duration", "2", "--timeout-ms", "500", "--drop-sensor", "5"},
      {"s.toml", "--latency", "3", "--heartbeat-error", "--garbage-every", "100", "--fault-at", "1.5", "--priority", "10"}};
  for (const auto& a : plant) c.add("plant_args", "valid", argv_bytes(a));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: fuzz_make_seeds OUT_DIR [CANDUMP_LOG]\n";
    return 2;
  }
  Corpus c(argv[1]);
  add_frames(c, "valid", valid_frames());
  add_args(c);
  if (argc == 3) {
    const std::vector<hal::CanFrame> hil = read_candump(argv[2]);
    if (hil.empty()) {
      std::cerr << "fuzz_make_seeds: no frames in " << argv[2] << "\n";
      return 1;
    }
    add_frames(c, "hil", hil);
    std::cout << "fuzz_make_seeds: " << hil.size() << " frames read from " << argv[2] << "\n";
  }
  return 0;
}
