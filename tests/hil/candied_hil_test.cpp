// The DBC checked by a third-party parser: the npm package candied parses
// firmware/protocol/twip.dbc with no error and decodes the candump log of a lockstep HIL run
// (tests/protocol/candied_decode.cjs); every signal of every frame must agree with what the
// project's own decoders make of the same frame. Runs with the drivers emulated as ODrive
// 0.6 and as 0.5 (twip.dbc describes the 0.6 heartbeat, so on 0.5 only its bytes 0-4 are
// compared). The test installs candied itself into TWIP_NPM_DIR; without node, or where npm
// cannot reach the registry, it prints why and exits 77 (ctest: skipped).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>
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
#include "tests/hil/hil_fixture.hpp"

using namespace twip;
using namespace twip::test;
namespace od = twip::protocol::odrive;

namespace {

constexpr const char* kCandied = "candied@2.2.0";
using Signals = std::map<std::string, double>;

double d(float v) { return static_cast<double>(v); }
double b(bool v) { return v ? 1.0 : 0.0; }

// What the project's decoders make of a frame, by the DBC's signal names; nullopt when the
// frame is not one of ours or its decoder rejects it.
std::optional<Signals> project_signals(const hal::CanFrame& f, od::Generation g) {
  namespace p = twip::protocol;
  const auto take = [](const auto& decoded, auto fields) -> std::optional<Signals> {
    if (!decoded.ok()) return std::nullopt;
    return fields(decoded.value);
  };
  const uint8_t node = od::node_of(f.id);
  if (!f.extended && f.id < p::kSyncId && (node == p::kLeftMotorNodeId || node == p::kRightMotorNodeId)) {
    switch (static_cast<od::Cmd>(od::cmd_of(f.id))) {
      case od::Cmd::kGetVersion:
        return take(od::decode_version(f, node), [](const od::Version& v) {
          return Signals{{"Protocol_Version", v.protocol_version}, {"Hw_Version_Major", v.hw_major},
                         {"Hw_Version_Minor", v.hw_minor},         {"Hw_Version_Variant", v.hw_variant},
                         {"Fw_Version_Major", v.fw_major},         {"Fw_Version_Minor", v.fw_minor},
                         {"Fw_Version_Revision", v.fw_revision},   {"Fw_Version_Unreleased", v.fw_unreleased}};
        });
      case od::Cmd::kHeartbeat:
        return take(od::decode_heartbeat(f, node, g), [g](const od::Heartbeat& h) {
          Signals s{{"Axis_Error", static_cast<double>(h.axis_error)}, {"Axis_State", static_cast<double>(h.axis_state)}};
          if (g == od::Generation::k06) {
            s["Procedure_Result"] = h.procedure_result;
            s["Trajectory_Done"] = b(h.trajectory_done);
          }
          return s;
        });
      case od::Cmd::kEstop:
        return take(od::decode_estop(f, node), [](const od::Estop&) { return Signals{}; });
      case od::Cmd::kSetAxisState:
        return take(od::decode_set_axis_state(f, node), [](const od::SetAxisState& m) {
          return Signals{{"Axis_Requested_State", static_cast<double>(m.requested)}};
        });
      case od::Cmd::kGetEncoderEstimates:
        return take(od::decode_encoder_estimates(f, node), [](const od::EncoderEstimates& m) {
          return Signals{{"Pos_Estimate", d(m.pos_turns)}, {"Vel_Estimate", d(m.vel_turns_per_s)}};
        });
      case od::Cmd::kGetEncoderCount:
        return take(od::decode_encoder_count(f, node), [](const od::EncoderCount& m) {
          return Signals{{"Shadow_Count", m.shadow_count}, {"Count_In_Cpr", m.count_in_cpr}};
        });
      case od::Cmd::kSetControllerMode:
        return take(od::decode_set_controller_mode(f, node), [](const od::SetControllerMode& m) {
          return Signals{{"Control_Mode", static_cast<double>(m.control_mode)},
                         {"Input_Mode", static_cast<double>(m.input_mode)}};
        });
      case od::Cmd::kSetInputTorque:
        return take(od::decode_set_input_torque(f, node),
                    [](const od::SetInputTorque& m) { return Signals{{"Input_Torque", d(m.torque_nm)}}; });
      default:
        return std::nullopt;
    }
  }
  const auto imu = [](const char* axis) {
    return [axis](const p::ImuAxes& a) {
      const bool gyro = axis[0] == 'G';
      Signals s{{"Sequence", a.sequence}};
      for (int i = 0; i < 3; ++i) {
        const std::string name = std::string(axis) + static_cast<char>('X' + i);
        s[name] = d(gyro ? gyro_from_raw(a.raw[i]) : accel_from_raw(a.raw[i]));
      }
      return s;
    };
  };
  switch (f.id) {
    case p::kSyncId:
      return take(p::decode_sync(f), [](const p::Sync& s) { return Signals{{"Tick", static_cast<double>(s.tick)}}; });
    case p::kImuGyroId:
      return take(p::decode_imu_gyro(f), imu("Gyro_"));
    case p::kImuAccelId:
      return take(p::decode_imu_accel(f), imu("Accel_"));
    case p::kTelemetryStateId:
      return take(p::decode_telemetry_state(f), [](const p::TelemetryState& t) {
        return Signals{{"Mode", static_cast<double>(t.mode)}, {"Fault", static_cast<double>(t.fault)},
                       {"Theta_B", d(t.theta_b_rad)}, {"Alpha_Hat", d(t.alpha_hat_rad)},
                       {"Theta_B_Ref", d(t.theta_b_ref_rad)}};
      });
    case p::kTelemetryTorqueId:
      return take(p::decode_telemetry_torque(f), [](const p::TelemetryTorque& t) {
        return Signals{{"Torque_Left", d(t.torque_nm[0])}, {"Torque_Right", d(t.torque_nm[1])},
                       {"Tau_Cmd", d(t.tau_cmd_nm)}, {"Enable", b(t.enable)}, {"Saturated", b(t.saturated)}};
      });
    case p::kTelemetryTimingId:
      return take(p::decode_telemetry_timing(f), [](const hal::LoopTiming& t) {
        return Signals{{"Period", static_cast<double>(t.period_us)}, {"Wake_Latency", static_cast<double>(t.wake_latency_us)},
                       {"Compute", static_cast<double>(t.compute_us)}, {"Overruns", static_cast<double>(t.overruns)}};
      });
    case p::kTraceReferenceId:
      return take(p::decode_trace_reference(f), [](const p::TraceReference& t) {
        return Signals{{"Pos_Ref", d(t.pos_ref_m)}, {"Vel_Ref", d(t.vel_ref_mps)}};
      });
    case p::kTraceEstimateId:
      return take(p::decode_trace_estimate(f), [](const p::TraceEstimate& t) {
        return Signals{{"Theta_B_Ref", d(t.theta_b_ref_rad)}, {"Alpha_Hat", d(t.alpha_hat_rad)}};
      });
    case p::kTraceYawId:
      return take(p::decode_trace_yaw(f), [](const p::TraceYaw& t) {
        return Signals{{"Yaw_Rate_Ref", d(t.yaw_rate_ref_radps)}, {"Yaw_Rate", d(t.yaw_rate_radps)}};
      });
    case p::kTracePositionId:
      return take(p::decode_trace_position(f),
                  [](const p::TracePosition& t) { return Signals{{"Pos", d(t.pos_m)}, {"Vel", d(t.vel_mps)}}; });
    case p::kTraceCommandId:
      return take(p::decode_trace_command(f), [](const p::TraceCommand& t) {
        return Signals{{"Tau_Cmd", d(t.tau_cmd_nm)}, {"Mode", static_cast<double>(t.mode)},
                       {"Fault", static_cast<double>(t.fault)}, {"Enable", b(t.enable)}, {"Saturated", b(t.saturated)},
                       {"Tracking_Hold", b(t.tracking_hold)}};
      });
    case p::kTelemetryStatusId:
      return take(p::decode_telemetry_status(f), [](const p::TelemetryStatus& t) {
        return Signals{{"Heading", d(t.heading_rad)},       {"Yaw_Rate", d(t.yaw_rate_radps)},
                       {"Yaw_Rate_Ref", d(t.yaw_rate_ref_radps)}, {"Disarming", b(t.disarming)},
                       {"Arm_Ready", b(t.arm_ready)},       {"Link_Fresh", b(t.link_fresh)},
                       {"Config_Invalid", b(t.config_error != 0)}, {"Config_Source", t.config_source},
                       {"Params_Unapplied", b(t.params_unapplied)}, {"Config_Error", t.config_error},
                       {"Tracking_Hold", b(t.tracking_hold)}};
      });
    case p::kParamRequestId:
      return take(p::decode_param_request(f), [](const p::ParamRequest& r) {
        return Signals{{"Op", static_cast<double>(r.op)}, {"Seq", r.seq}, {"Index", r.index}, {"Value", d(r.value)}};
      });
    case p::kParamResponseId:
      return take(p::decode_param_response(f), [](const p::ParamResponse& r) {
        return Signals{{"Op", static_cast<double>(r.op)}, {"Reason", static_cast<double>(r.reason)},
                       {"Seq", r.seq}, {"Index", r.index}, {"Value", d(r.value)}};
      });
    case p::kTelemetryLinkId:
      return take(p::decode_telemetry_link(f), [](const p::TelemetryLink& t) {
        return Signals{{"Bad_Checksum", static_cast<double>(t.bad_checksum)},
                       {"Out_Of_Range", static_cast<double>(t.out_of_range)},
                       {"Bad_Format", static_cast<double>(t.bad_format)},
                       {"Repeated_Counter", static_cast<double>(t.repeated_counter)},
                       {"Skipped_Counter", static_cast<double>(t.skipped_counter)}};
      });
    case p::kDriveCommandId:
      // the decoder checks the CRC and keeps no copy of it: every other signal is compared
      return take(p::decode_drive_command(f), [](const p::DriveCommand& c) {
        return Signals{{"Speed_Target", d(c.speed_mps)}, {"Yaw_Rate_Target", d(c.yaw_rate_radps)},
                       {"Request", static_cast<double>(c.request)}, {"Counter", c.counter}};
      });
    case p::kNmtId:
      return take(p::decode_nmt(f), [](const p::Nmt& n) {
        return Signals{{"Nmt_Command", static_cast<double>(n.command)}, {"Nmt_Node", n.node_id}};
      });
    default:
      return std::nullopt;
  }
}

// A candump -L line back into a frame (the log's own format, candump_log.hpp).
std::optional<hal::CanFrame> parse_line(const std::string& line) {
  const std::regex re(R"(^\(\d+\.\d+\) \S+ ([0-9A-F]{3}|[0-9A-F]{8})#(R(\d?)|[0-9A-F]*)$)");
  std::smatch m;
  if (!std::regex_match(line, m, re)) return std::nullopt;
  hal::CanFrame f;
  f.id = static_cast<uint32_t>(std::stoul(m[1].str(), nullptr, 16));
  f.extended = m[1].length() == 8;
  const std::string data = m[2].str();
  if (!data.empty() && data[0] == 'R') {
    f.remote = true;
    f.dlc = static_cast<uint8_t>(m[3].length() ? std::stoi(m[3].str()) : 0);
    return f;
  }
  f.dlc = static_cast<uint8_t>(data.size() / 2);
  for (size_t i = 0; i < f.dlc; ++i) f.data[i] = static_cast<uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
  return f;
}

std::string npm_dir() { return TWIP_NPM_DIR; }

// Runs the lockstep pair for 2 s with the drivers at `generation`; returns the plant's candump log.
std::string lockstep_log(const std::string& dir, const std::string& generation) {
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 2.0);
  const std::string log = dir + "/plant" + generation + ".candump";
  HilPair p = start_lockstep(scenario, {"--candump", log, "--odrive", generation}, {"--odrive", generation});
  const auto plant_rc = p.plant->wait(120s);
  const auto fw_rc = p.fw->wait(10s);
  INFO("plant: " << p.plant->out() << p.plant->err() << " fw: " << p.fw->out() << p.fw->err());
  REQUIRE(plant_rc.has_value());
  REQUIRE(fw_rc.has_value());
  REQUIRE(*plant_rc == 0);
  REQUIRE(*fw_rc == 0);
  return log;
}

}  // namespace

TEST_CASE("GIVEN lockstep candump logs at ODrive 0.6 and 0.5 WHEN candied decodes them with twip.dbc THEN the DBC parses with no error and every signal of every frame equals the project decoders'") {
  const std::string dir = scratch_dir("candied");
  for (const std::string generation : {"0.6", "0.5"}) {
    CAPTURE(generation);
    const od::Generation g = generation == "0.5" ? od::Generation::k05 : od::Generation::k06;
    const std::string log = lockstep_log(dir, generation);
    const std::string decoded = dir + "/candied" + generation + ".txt";
    const std::string cmd = "NODE_PATH=" + npm_dir() + "/node_modules node tests/protocol/candied_decode.cjs "
                            "firmware/protocol/twip.dbc " + log + " > " + decoded + " 2> " + dir + "/candied.err";
    REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, read_file(dir + "/candied.err"));

    std::istringstream lines(read_file(log));
    std::istringstream answers(read_file(decoded));
    std::string header;
    std::getline(answers, header);
    INFO("candied: " << read_file(dir + "/candied.err"));
    CHECK(header == "errors 0");
    int frames = 0, data_frames = 0, rejected = 0, mismatched = 0;
    std::string line, answer;
    while (std::getline(lines, line)) {
      REQUIRE(std::getline(answers, answer));
      ++frames;
      const auto frame = parse_line(line);
      REQUIRE_MESSAGE(frame.has_value(), line);
      std::istringstream a(answer);
      std::string number, id, name;
      a >> number >> id >> name;
      REQUIRE(std::stoul(id) == frame->id);
      if (frame->remote) {
        CHECK(name == "remote");
        continue;
      }
      ++data_frames;
      const auto ours = project_signals(*frame, g);
      if (!ours) {
        if (rejected++ == 0) MESSAGE("project decoders reject: " << line);
        continue;
      }
      REQUIRE_MESSAGE(name != "?", "candied does not know " << line);
      Signals theirs;
      for (std::string kv; a >> kv;) theirs[kv.substr(0, kv.find('='))] = std::stod(kv.substr(kv.find('=') + 1));
      for (const auto& [signal, value] : *ours) {
        const auto it = theirs.find(signal);
        // Scaled integers: the DBC factor is the project LSB to 17 digits; floats are bit-exact.
        const bool same = it != theirs.end() && std::fabs(it->second - value) <= 1e-6 * std::fabs(value) + 1e-9;
        if (!same && mismatched++ == 0)
          MESSAGE("first mismatch: " << line << " " << signal << " ours " << value << " candied " << answer);
      }
      const size_t checksum = frame->id == twip::protocol::kDriveCommandId ? 1u : 0u;
      if (g == od::Generation::k06 && theirs.size() != ours->size() + checksum && mismatched++ == 0)
        MESSAGE("signal sets differ: " << line << " -> " << answer);
    }
    CHECK(frames > 10000);  // 2 s of 1 kHz ticks, a dozen frames each
    CHECK(data_frames > 10000);
    CHECK(rejected == 0);
    CHECK(mismatched == 0);
  }
  std::filesystem::remove_all(dir);
}

int main(int argc, char** argv) {
  if (std::system("command -v node >/dev/null 2>&1") != 0) {
    std::printf("SKIP: node is not on PATH (Debian: apt-get install nodejs npm)\n");
    return 77;
  }
  const std::string marker = npm_dir() + "/node_modules/candied/package.json";
  if (std::system(("test -f " + marker).c_str()) != 0) {
    const std::string install = "mkdir -p " + npm_dir() + " && npm install --no-audit --no-fund --prefix " + npm_dir() +
                                " " + kCandied + " > " + npm_dir() + "/install.log 2>&1";
    if (std::system(install.c_str()) != 0) {
      std::printf("SKIP: npm could not install %s (no registry?): see %s/install.log\n", kCandied, npm_dir().c_str());
      return 77;
    }
  }
  doctest::Context context(argc, argv);
  return context.run();
}
