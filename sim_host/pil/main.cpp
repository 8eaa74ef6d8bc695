// twip-pil: processor-in-the-loop. Boots the cross-compiled PIL image (platform/
// qemu-netduinoplus2/pil_main.cpp) in qemu-system-arm, connects to its USART1 over a UNIX
// socket in SLCAN framing, and runs the scenario with the plant as lockstep time master
// (sim_host/bus run_on_bus: the plant emulating the two ODrives, the IMU and SYNC, exactly
// as twip-plant does over UDP). Every frame is recorded; afterwards the frames the plant
// sent are replayed through a host build of the same FirmwareApp, and the torque commands
// of the two builds are compared.
//
//   twip-pil --image twip-pil-qemu.elf --scenario paper-piecewise.toml --duration 3
//            [--qemu qemu-system-arm] [--no-icount] [--log run.csv] [--tolerance 1e-4]
//            [--estop-at S] [--params URL]
//
// The operator is the plant's side too, in drive-command frames over SLCAN: arm once the
// image reports STANDBY, then the scenario's speed at 50 Hz (the image follows the remote
// reference), and with --estop-at an e-stop S seconds after release, held to the end.
//
// --params URL (a bus URL, platform/linux/can_bus_url.hpp) relays a parameter host's link
// (twip-param) to the image: its parameter requests go out at the start of the next tick, the
// image's parameter answers come back. A committed set restarts the image's loop (BOOT), as
// on every runner; the run's checks then judge what the robot did.
//
// Exit 0: no torque before the arm press; the robot did not fall, the firmware balanced to
// the end (with --estop-at: the e-stop tick's torques were zero and both axes idled) and
// idled on NMT Stop, and every torque pair agreed within the tolerance. 1: a check failed. 2: bad usage.
// 3: the firmware or QEMU was lost.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/config/param_table.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "platform/linux/can_bus_url.hpp"
#include "sim_host/bus/bus_run.hpp"
#include "sim_host/pil/firmware_replay.hpp"
#include "sim_host/pil/frame_recorder.hpp"
#include "sim_host/pil/operator_checks.hpp"
#include "sim_host/pil/pil_config_check.hpp"
#include "sim_host/pil/qemu_process.hpp"
#include "sim_host/pil/slcan_socket_bus.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace {

using namespace twip;
using namespace twip::sim;

struct Args {
  std::string image, scenario, qemu = "qemu-system-arm", log;
  double duration_s = -1.0;  // < 0: the scenario's
  double tolerance_nm = 1e-4;
  double estop_at_s = -1.0;  // < 0: no e-stop
  bool icount = true;
  std::string params_bus;  // --params URL: relay twip-param to the image
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(k + " needs a value");
      return argv[++i];
    };
    auto number = [&](const std::string& v) {
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(d) || d < 0.0) throw UsageError(k + ": not a number >= 0: " + v);
      return d;
    };
    if (k == "--image") a.image = value();
    else if (k == "--scenario") a.scenario = value();
    else if (k == "--qemu") a.qemu = value();
    else if (k == "--log") a.log = value();
    else if (k == "--duration") a.duration_s = number(value());
    else if (k == "--tolerance") a.tolerance_nm = number(value());
    else if (k == "--estop-at") a.estop_at_s = number(value());
    else if (k == "--no-icount") a.icount = false;
    else if (k == "--params") a.params_bus = value();
    else throw UsageError("unknown option " + k);
  }
  if (a.image.empty() || a.scenario.empty()) throw UsageError("--image and --scenario are required");
  return a;
}

// max |theta_b| over the run log (column 5).
double max_tilt(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c < 5 && std::getline(ss, cell, ','); ++c) {
    }
    worst = std::max(worst, std::fabs(std::strtod(cell.c_str(), nullptr)));
  }
  return worst;
}

// The firmware's mode at the end, from the image's "pil: ... mode N" line (-1 if absent).
int final_mode(const std::string& output) {
  const auto line = output.find("pil: stopped");
  const auto at = line == std::string::npos ? line : output.find(" mode ", line);
  return at == std::string::npos ? -1 : std::atoi(output.c_str() + at + 6);
}

int run(const Args& a) {
  Scenario s = load_scenario(a.scenario);
  if (a.duration_s >= 0.0) s.run.duration_s = a.duration_s;
  if (const std::string bad = pil_config_mismatch(s); !bad.empty()) {
    std::cerr << "twip-pil: " << a.scenario << ": the PIL image is not built for this scenario: " << bad << "\n";
    return 2;
  }
  char dir_template[] = "/tmp/twip-pil-XXXXXX";
  if (!::mkdtemp(dir_template)) throw std::runtime_error("cannot create a temporary directory");
  const std::filesystem::path dir = dir_template;
  const std::string log_path = a.log.empty() ? (dir / "run.csv").string() : a.log;

  const auto t0 = std::chrono::steady_clock::now();
  QemuOptions q;
  q.qemu = a.qemu;
  q.image = a.image;
  q.socket_path = (dir / "usart1.sock").string();
  q.icount = a.icount;
  QemuProcess qemu(q);
  BusRunResult result;
  std::vector<RecordedFrame> record;
  std::vector<protocol::ParamResponse> param_answers;
  int qemu_status = -1;
  try {
    SlcanSocketBus link(q.socket_path, 10000);
    FrameRecorder recorder(link);
    BusRunOptions opt;
    opt.firmware_timeout_us = 5000000;  // a loaded CI machine may stall QEMU for a while
    opt.start_timeout_us = 30000000;
    opt.drive_every_ticks = std::max(1, static_cast<int>(std::lround(0.02 / s.plant.tick_s)));  // 50 Hz
    opt.estop_at_s = a.estop_at_s;
    // The parameter protocol on the target (its RAM-backed store): info and one get, at tick
    // 10; the answers are taken from the frames the image sends.
    // Its seqs (0xF1, 0xF2) tell its answers from a relayed host's.
    const auto tilt = static_cast<uint16_t>(config::field_index("supervisor.tilt_limit"));
    std::unique_ptr<platform::CanBackend> params_bus;
    if (!a.params_bus.empty()) {
      params_bus = platform::open_can_bus(a.params_bus);
      auto* udp = dynamic_cast<platform::UdpCanBus*>(params_bus.get());
      std::printf("twip-pil: parameters relayed from %s%s\n", params_bus->describe().c_str(),
                  udp ? (" port " + std::to_string(udp->local_port())).c_str() : "");
      std::fflush(stdout);
    }
    opt.on_tick = [&](uint32_t tick, bool) {
      if (tick == 10) {
        recorder.send(protocol::encode_param_request({protocol::ParamOp::kInfo, 0xF1, 0, 0.0f}));
        recorder.send(protocol::encode_param_request({protocol::ParamOp::kGet, 0xF2, tilt, 0.0f}));
      }
      hal::CanFrame f;
      while (params_bus && params_bus->receive(f, 0) == hal::CanResult::kOk) {
        if (!f.extended && f.id == protocol::kParamRequestId) recorder.send(f);  // only parameter requests
      }
    };
    opt.tap = [&](const hal::CanFrame& f) {
      if (f.extended || f.id != protocol::kParamResponseId) return;
      if (params_bus) params_bus->send(f);
      const auto d = protocol::decode_param_response(f);
      if (d.ok() && (d.value.seq == 0xF1 || d.value.seq == 0xF2)) param_answers.push_back(d.value);
    };
    RunLog log(log_path);
    result = run_on_bus(s, recorder, opt, &log);
    log.close();
    record = recorder.frames();
    qemu_status = qemu.wait(10000);
  } catch (const FirmwareLost& e) {
    qemu.wait(2000);
    std::cerr << "twip-pil: " << e.what() << "\n" << qemu.output();
    std::filesystem::remove_all(dir);
    return 3;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << qemu.output();

  const TorqueComparison c = replay_on_host(record);
  const double tilt = max_tilt(log_path);
  const int mode = final_mode(qemu.output());
  const OperatorChecks op = check_operator(record);
  const bool estop = a.estop_at_s >= 0.0;
  const bool powerup_ok = op.arm_sent && op.torques_before_arm >= 2 && op.nonzero_before_arm == 0;
  const bool estop_ok = op.estop_sent && op.estop_next_tick_zero && op.nonzero_after_estop == 0 && op.idled_after_estop &&
                        mode == static_cast<int>(Mode::kFault);
  const bool balanced = !result.run.fell && mode == static_cast<int>(Mode::kBalance);
  const size_t want_pairs = 2 * static_cast<size_t>(result.run.ticks);
  const bool torques_ok = c.compared >= want_pairs && c.max_abs_diff_nm <= a.tolerance_nm;
  std::printf("twip-pil: %s, %s, %.3f s simulated (%d ticks + %d held) in %.1f s wall, QEMU %s\n", s.name.c_str(),
              controller_name(s.controller), result.run.end_time_s, result.run.ticks, result.run.held_ticks, wall_s,
              a.icount ? "-icount shift=0" : "without -icount");
  std::printf("twip-pil: balanced %s (fell %s, max |theta_b| %.4f rad, final mode %d); drivers idled on NMT Stop %s; "
              "QEMU exit %d\n",
              balanced ? "yes" : "NO", result.run.fell ? "yes" : "no", tilt, mode, result.firmware_idled ? "yes" : "NO",
              qemu_status);
  std::printf("twip-pil: torque target vs host replay: %zu pairs (target sent %zu, host %zu), max |diff| %.3g N m "
              "(tolerance %.3g) at pair %zu, bit-identical %zu of %zu; other frames identical %zu of %zu\n",
              c.compared, c.target_frames, c.host_frames, c.max_abs_diff_nm, a.tolerance_nm, c.worst_index,
              c.bit_identical, c.compared, c.other_identical, c.other_frames);
  std::printf("twip-pil: power-up: %zu torque frames before the arm press, %zu not zero: %s\n", op.torques_before_arm,
              op.nonzero_before_arm, powerup_ok ? "ok" : "FAILED");
  if (estop)
    std::printf("twip-pil: e-stop at %.3f s: the next tick's torques zero %s, %zu nonzero after, both axes idle %s: %s\n",
                a.estop_at_s, op.estop_next_tick_zero ? "yes" : "NO", op.nonzero_after_estop,
                op.idled_after_estop ? "yes" : "NO", estop_ok ? "ok" : "FAILED");
  const bool params_ok = param_answers.size() == 2 && param_answers[0].reason == protocol::ParamReason::kOk &&
                         param_answers[0].index == config::param_fields().size() &&
                         param_answers[0].value == static_cast<float>(config::table_schema()) &&
                         param_answers[1].reason == protocol::ParamReason::kOk &&
                         param_answers[1].value == config::FirmwareConfig{}.tilt_limit_rad;
  std::printf("twip-pil: parameters (RAM store): %zu answers; info %u fields, schema 0x%04X; get supervisor.tilt_limit "
              "= %g: %s\n",
              param_answers.size(), param_answers.empty() ? 0u : static_cast<unsigned>(param_answers[0].index),
              param_answers.empty() ? 0u : static_cast<unsigned>(param_answers[0].value),
              param_answers.size() < 2 ? -1.0 : static_cast<double>(param_answers[1].value), params_ok ? "ok" : "FAILED");
  const bool pass = powerup_ok && (estop ? estop_ok : balanced) && result.firmware_idled && qemu_status == 0 &&
                    torques_ok && params_ok;
  std::printf("twip-pil: %s\n", pass ? "PASS" : "FAIL");
  if (a.log.empty()) std::filesystem::remove_all(dir);
  else std::filesystem::remove(q.socket_path);
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const UsageError& e) {
    std::cerr << "twip-pil: " << e.what() << "\n";
    return 2;
  } catch (const ScenarioError& e) {
    std::cerr << "twip-pil: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "twip-pil: " << e.what() << "\n";
    return 3;
  }
}
