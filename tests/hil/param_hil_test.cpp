// twip-param round trip in lockstep host-in-the-loop: twip-plant (time master, paced at
// wall-clock speed) relays its operator link to twip-fw, which keeps its parameters in a
// file (--param-file); twip-param talks over that link. Set, save, restart twip-fw: the
// value is back; a bad value and a set while balancing are refused with their reasons and
// change nothing.

#include <doctest/doctest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "platform/linux/udp_can_bus.hpp"
#include "tests/hil/child_process.hpp"
#include "tests/hil/hil_fixture.hpp"

using namespace twip::test;

namespace {

struct Rig {
  std::unique_ptr<ChildProcess> plant, fw;
  uint16_t operator_port = 0;
};

Rig start(const std::string& scenario, const std::string& param_file, bool arm) {
  Rig r;
  std::vector<std::string> pa{TWIP_PLANT_BIN, "--lockstep", "--pace", "--scenario", scenario,
                              "--bus", "udp:127.0.0.1:0", "--operator", "udp:127.0.0.1:0", "--duration", "60"};
  if (!arm) pa.push_back("--no-timeline");
  r.plant = std::make_unique<ChildProcess>(pa);
  const std::string first = r.plant->first_line(10s);
  const uint16_t port = plant_port(first);
  std::smatch m;
  REQUIRE_MESSAGE(std::regex_search(first, m, std::regex(R"(operator port (\d+))")), first);
  r.operator_port = static_cast<uint16_t>(std::stoi(m[1].str()));
  r.fw = std::make_unique<ChildProcess>(std::vector<std::string>{
      TWIP_FW_BIN, "--lockstep", "--scenario", scenario, "--bus",
      "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(port), "--param-file", param_file});
  return r;
}

void stop(Rig& r) {
  r.fw->signal(SIGTERM);
  const auto f = r.fw->wait(10s);
  r.plant->signal(SIGTERM);
  const auto p = r.plant->wait(10s);
  INFO("fw: " << r.fw->out() << r.fw->err());
  INFO("plant: " << r.plant->out() << r.plant->err());
  REQUIRE(f.has_value());
  REQUIRE(p.has_value());
  CHECK(*f == 0);
}

struct Result {
  int code = -1;
  std::string out, err;
};

Result twip_param(const Rig& r, const std::vector<std::string>& args) {
  std::vector<std::string> a{TWIP_PARAM_BIN, "--timeout-ms", "5000", "--bus",
                             "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(r.operator_port)};
  a.insert(a.end(), args.begin(), args.end());
  ChildProcess p(a);
  const auto code = p.wait(60s);
  REQUIRE(code.has_value());
  return {*code, p.out(), p.err()};
}

// Watches the firmware's telemetry on the operator link (a request registers this socket as
// the link's peer) until the state frame shows `mode`; the latest status frame in `status`.
bool wait_mode(const Rig& r, twip::Mode mode, twip::protocol::TelemetryStatus& status) {
  twip::platform::UdpCanParams p;
  p.local = {"127.0.0.1", 0};
  p.peer = twip::platform::UdpEndpoint{"127.0.0.1", r.operator_port};
  twip::platform::UdpCanBus bus(p);
  bus.send(twip::protocol::encode_param_request({twip::protocol::ParamOp::kInfo, 1, 0, 0.0f}));
  bool status_seen = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline) {
    twip::hal::CanFrame f;
    if (bus.receive(f, 100000) != twip::hal::CanResult::kOk) continue;
    if (f.id == twip::protocol::kTelemetryStatusId) {
      const auto d = twip::protocol::decode_telemetry_status(f);
      if (d.ok()) {
        status = d.value;
        status_seen = true;
      }
    }
    if (f.id != twip::protocol::kTelemetryStateId) continue;
    const auto d = twip::protocol::decode_telemetry_state(f);
    if (d.ok() && d.value.mode == mode && status_seen) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("GIVEN twip-fw with a parameter file in lockstep HIL WHEN twip-param sets and saves a value and twip-fw "
          "restarts THEN the value is back; a bad value and a set while balancing are refused and change nothing") {
  const std::string dir = scratch_dir("param");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  const std::string params = dir + "/robot.params";
  twip::protocol::TelemetryStatus status;

  // GIVEN a first start: no stored copy, the robot held in STANDBY (no arm)
  Rig one = start(scenario, params, false);
  REQUIRE_MESSAGE(one.fw->err_has("parameters: defaults of " + params, 10s), one.fw->err());
  REQUIRE(wait_mode(one, twip::Mode::kStandby, status));
  CHECK(status.config_source == 0);  // compiled-in (here: the scenario's) defaults
  CHECK_FALSE(status.params_unapplied);
  Result r = twip_param(one, {"get", "supervisor.tilt_limit"});
  CHECK(r.code == 0);
  CHECK(r.out == "0.8\n");
  // WHEN a value is set and saved
  r = twip_param(one, {"set", "supervisor.tilt_limit", "0.7"});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(r.out.find("supervisor.tilt_limit = 0.7 rad") != std::string::npos);
  // AND a value out of its range is refused with its reason
  r = twip_param(one, {"set", "robot.m_b", "5000"});
  CHECK(r.code == 4);
  CHECK(r.err == "twip-param: set robot.m_b 5000: refused: out of range [1, 1000] kg; it stays 26.293\n");
  // AND a set the whole configuration does not hold together with
  r = twip_param(one, {"set", "gains.c2", "1"});
  CHECK(r.code == 4);
  CHECK(r.err.find("refused: the whole configuration fails its check at gains.c2") != std::string::npos);
  r = twip_param(one, {"save"});
  CHECK(r.code == 0);
  r = twip_param(one, {"dump"});
  CHECK(r.code == 0);
  CHECK(r.out.find("\n[supervisor]\n") != std::string::npos);
  CHECK(r.out.find("\ntilt_limit = 0.7  #") != std::string::npos);
  CHECK(r.out.find("\nm_b = 26.293  #") != std::string::npos);  // the refused value changed nothing
  CHECK(r.out.find("\nc2 = 6.0  #") != std::string::npos);
  REQUIRE(wait_mode(one, twip::Mode::kStandby, status));
  CHECK_FALSE(status.params_unapplied);  // the committed set runs at once (STANDBY)
  stop(one);
  // THEN the one set committed was applied: 2 refusals, 1 set rebuilt from
  CHECK(one.fw->out().find("twip-fw: parameters: answered") != std::string::npos);
  CHECK(one.fw->out().find("refused 2, malformed 0; sets applied 1, not applied 0") != std::string::npos);

  // WHEN twip-fw restarts on the same file, and this time the robot is armed
  Rig two = start(scenario, params, true);
  REQUIRE_MESSAGE(two.fw->err_has("parameters: sector A of " + params, 10s), two.fw->err());
  // THEN the value is back, and the status says where it came from
  r = twip_param(two, {"get", "supervisor.tilt_limit"});
  CHECK(r.code == 0);
  CHECK(r.out == "0.7\n");
  REQUIRE(wait_mode(two, twip::Mode::kBalance, status));
  CHECK(status.config_source == 1);
  CHECK_FALSE(status.params_unapplied);
  // AND while balancing a set is refused and changes nothing
  r = twip_param(two, {"set", "supervisor.tilt_limit", "0.6"});
  CHECK(r.code == 4);
  CHECK(r.err == "twip-param: set supervisor.tilt_limit 0.6: refused: not in STANDBY; it stays 0.7\n");
  r = twip_param(two, {"save"});
  CHECK(r.code == 4);
  r = twip_param(two, {"get", "supervisor.tilt_limit"});
  CHECK(r.out == "0.7\n");
  stop(two);
  CHECK(two.fw->out().find("sets applied 0, not applied 0") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN twip-fw in STANDBY WHEN twip-param loads a robot file THEN every field runs, the gains designed for that robot; a robot file with a mistake sends nothing") {
  const std::string dir = scratch_dir("param-load");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  twip::protocol::TelemetryStatus status;
  Rig rig = start(scenario, dir + "/robot.params", false);
  REQUIRE(wait_mode(rig, twip::Mode::kStandby, status));
  // WHEN the heavier, taller robot's file is loaded (it gives no gains)
  Result r = twip_param(rig, {"load", "robots/heavy-tall.toml"});
  INFO(r.err);
  CHECK(r.code == 0);
  // THEN its body runs, with the LQR set CARE designs for it (not the paper's 156.03365)
  r = twip_param(rig, {"get", "robot.m_b"});
  CHECK(r.out == "31.552\n");
  r = twip_param(rig, {"get", "gains.lqr_k1"});
  CHECK(r.out.rfind("194.05", 0) == 0);
  // AND a robot file missing a required key is one line naming it, exit 2, and nothing changes
  std::ofstream(dir + "/bad.toml") << "[robot]\nm_b = 40\n";
  r = twip_param(rig, {"load", dir + "/bad.toml"});
  CHECK(r.code == 2);
  CHECK(r.err.find("bad.toml:1: key 'robot.m_w': missing") != std::string::npos);
  r = twip_param(rig, {"get", "robot.m_b"});
  CHECK(r.out == "31.552\n");
  stop(rig);
  std::filesystem::remove_all(dir);
}
