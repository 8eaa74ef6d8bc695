// twip-param's parts: values as text, the robot-file TOML of dump / load, the command line,
// and the client against the firmware's ParamServer in process.
#include <doctest/doctest.h>

#include <array>
#include <fstream>
#include <sstream>

#include <deque>
#include <random>
#include <string>
#include <vector>

#include "firmware/config/param_server.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "platform/linux/param/param_args.hpp"
#include "platform/linux/param/param_client.hpp"
#include "platform/linux/param/param_text.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "tests/config/fake_flash.hpp"

using namespace twip;
using namespace twip::platform;
using twip::config::FirmwareConfig;
using twip::protocol::ParamOp;
using twip::protocol::ParamReason;

namespace {

std::vector<float> values_of(const FirmwareConfig& c) {
  std::vector<float> v;
  for (const config::ParamField& f : config::param_fields()) v.push_back(f.get(c));
  return v;
}

// The firmware's end in process: every request answered at once by a ParamServer, with a
// telemetry frame before each answer (the bus is never only ours).
class ServerBus final : public CanBackend {
 public:
  explicit ServerBus(config::ParamServer& s) : server_(s) {}
  hal::CanResult send(const hal::CanFrame& f) override {
    hal::CanFrame noise;
    noise.id = protocol::kTelemetryStatusId;
    noise.dlc = 8;
    queue_.push_back(noise);
    hal::CanFrame answer;
    if (!mute && server_.handle(f, standby, answer)) queue_.push_back(answer);
    return hal::CanResult::kOk;
  }
  hal::CanResult receive(hal::CanFrame& f, uint32_t) override {
    if (queue_.empty()) return hal::CanResult::kTimeout;
    f = queue_.front();
    queue_.pop_front();
    return hal::CanResult::kOk;
  }
  hal::CanErrorStatus error_status() const override { return {}; }
  std::string describe() const override { return "in-process server"; }
  bool standby = true;
  bool mute = false;

 private:
  config::ParamServer& server_;
  std::deque<hal::CanFrame> queue_;
};

}  // namespace

TEST_CASE("GIVEN every field WHEN its value is written as text THEN it reads back as the same float") {
  std::mt19937 rng(5);
  for (const config::ParamField& f : config::param_fields()) {
    CAPTURE(f.name);
    const float v = f.get(FirmwareConfig{});
    float back = 0.0f;
    REQUIRE(parse_value(f, format_value(f, v), back));
    CHECK(back == v);
  }
  const config::ParamField& m_b = *config::find_field("robot.m_b");
  for (int i = 0; i < 10000; ++i) {
    const float v = std::uniform_real_distribution<float>(1.0f, 1000.0f)(rng);
    float back = 0.0f;
    REQUIRE(parse_value(m_b, format_value(m_b, v), back));
    REQUIRE(back == v);
  }
  // AND a choice reads by name and by number, a sign with its plus
  const config::ParamField& kind = *config::find_field("controller.kind");
  float v = 0.0f;
  CHECK(format_value(kind, 0.0f) == "lqr");
  CHECK(parse_value(kind, "smc", v));
  CHECK(v == 1.0f);
  CHECK(parse_value(kind, "2", v));
  CHECK(v == 2.0f);
  CHECK(parse_value(*config::find_field("motor.left.direction"), "+1", v));
  CHECK(v == 1.0f);
  CHECK_FALSE(parse_value(m_b, "26kg", v));
  CHECK_FALSE(parse_value(m_b, "", v));
}

TEST_CASE("GIVEN a config WHEN dumped as TOML and read back THEN every field has its value, in robot-file tables") {
  FirmwareConfig c;
  c.robot.m_b = 31.55f;
  c.motor[1].encoder_cpr = 4096;
  c.controller = ControllerKind::kLqr;
  c.torque_slew_nmps = 1e6f;
  const std::string text = dump_toml(values_of(c), config::table_schema());
  CHECK(text.find("\n[motor.left]\nnode_id = 1") != std::string::npos);
  CHECK(text.find("\n[robot]\nm_w = ") != std::string::npos);
  CHECK(text.find("kind = \"lqr\"") != std::string::npos);
  CHECK(text.find("torque_limit = 19.0") != std::string::npos);  // a real stays a TOML float
  const std::vector<FieldValue> read = read_toml(text, "dump.toml");
  REQUIRE(read.size() == config::param_fields().size());
  FirmwareConfig back;
  back.robot.m_b = 1.0f;
  for (const FieldValue& fv : read)
    REQUIRE(config::set_field(back, config::param_fields()[static_cast<size_t>(fv.index)], fv.value) ==
            config::SetResult::kOk);
  CHECK(config::ParamServer::same(back, c));
}

TEST_CASE("GIVEN a bad robot file WHEN read THEN one line names the file, line, key and reason") {
  const auto error_of = [](const std::string& text) {
    try {
      read_toml(text, "r.toml");
    } catch (const ParamFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of("[robot]\nm_b = 5000\n") == "r.toml:2: key 'robot.m_b': out of range [1, 1000] kg");
  CHECK(error_of("[robot]\nmass = 3\n") == "r.toml:2: key 'robot.mass': no such parameter (twip-param list names them)");
  CHECK(error_of("[motor.left]\nnode_id = 1.5\n") == "r.toml:2: key 'motor.left.node_id': must be a whole number");
  CHECK(error_of("[controller]\nkind = \"pid\"\n").find("must be one of \"lqr, smc, smc-epe, lqr-epe\"") != std::string::npos);
  CHECK(error_of("[robot]\nm_b = \"heavy\"\n") == "r.toml:2: key 'robot.m_b': must be a number");
  CHECK(error_of("[robot\n").rfind("r.toml:1: malformed TOML", 0) == 0);
  CHECK(error_of("[motor.left]\ndirection = 0\n") == "r.toml:2: key 'motor.left.direction': not -1 or +1 [-1, 1] -");
  CHECK(error_of("[robot]\nm_b = 30\n") == "no error");
}

TEST_CASE("GIVEN twip-param's command line WHEN parsed THEN each command takes its arguments, bad ones one line") {
  const ParamArgs set = parse_param_args({"--bus", "udp:127.0.0.1:0,peer=127.0.0.1:9", "set", "motor.left.direction", "-1"});
  CHECK(set.command == ParamCommand::kSet);
  CHECK(set.name == "motor.left.direction");
  CHECK(set.value == "-1");
  CHECK(set.bus == "udp:127.0.0.1:0,peer=127.0.0.1:9");
  CHECK(parse_param_args({"load", "r.toml", "--timeout-ms", "50"}).timeout_ms == 50u);
  CHECK_THROWS_WITH_AS(parse_param_args({"get"}), "get: needs NAME", ParamUsageError);
  CHECK_THROWS_WITH_AS(parse_param_args({"frob"}), "unknown command 'frob': list, get, set, save, reset, dump or load",
                       ParamUsageError);
  CHECK_THROWS_AS(parse_param_args({}), ParamUsageError);
  CHECK_THROWS_AS(parse_param_args({"list", "--verbose"}), ParamUsageError);
  CHECK_THROWS_AS(parse_param_args({"list", "--timeout-ms", "0"}), ParamUsageError);
}

TEST_CASE("GIVEN the client and a server WHEN requests go out THEN each answer is matched past other frames; a silent peer times out") {
  twip::test::FakeFlash flash(2, 256);
  config::ParamServer server(flash, FirmwareConfig{});
  server.boot();
  ServerBus bus(server);
  ParamClient client(bus, 50);
  const auto info = client.request(ParamOp::kInfo);
  CHECK(info.index == config::param_fields().size());
  const auto tilt = static_cast<uint16_t>(config::field_index("supervisor.tilt_limit"));
  CHECK(client.request(ParamOp::kSet, tilt, 0.6f).reason == ParamReason::kOk);
  CHECK(client.request(ParamOp::kCommit).reason == ParamReason::kOk);
  CHECK(client.request(ParamOp::kGet, tilt).value == 0.6f);
  CHECK(client.skipped_frames() == 4u);  // the telemetry before each answer
  bus.standby = false;
  const auto refused = client.request(ParamOp::kSet, tilt, 0.5f);
  CHECK(refused.reason == ParamReason::kNotInStandby);
  CHECK(refused.value == 0.6f);
  bus.mute = true;
  CHECK_THROWS_AS(client.request(ParamOp::kGet, tilt), ParamTimeout);
}

// twip-param dump writes a robot file (robots/*.toml): the robot-file loader reads it back
// as the same configuration, and twip-param load reads the shipped robot file.
TEST_CASE("GIVEN the compiled-in configuration WHEN dumped by twip-param THEN the robot-file loader reads the same values") {
  std::array<float, twip::config::kParamCount> values{};
  twip::config::to_values(twip::config::FirmwareConfig{}, values);
  const std::string text = twip::platform::dump_toml(values, twip::config::table_schema());
  const twip::sim::RobotFile f = twip::sim::parse_robot_file(text, "dump.toml");
  CHECK(f.lqr_given);
  CHECK(f.surface_given);
  for (const twip::config::ParamField& p : twip::config::param_fields()) {
    INFO(p.name);
    CHECK(p.get(f.config) == p.get(twip::config::FirmwareConfig{}));
  }
  std::ifstream in(TWIP_SOURCE_DIR "/robots/wip-bot.toml");
  std::ostringstream shipped;
  shipped << in.rdbuf();
  const auto read = twip::platform::read_toml(shipped.str(), "robots/wip-bot.toml");
  CHECK(read.size() == twip::config::kParamCount - 7);  // every row but the derived gains (lqr_k1..4, c1..3)
  for (const auto& v : read) CHECK(v.value == twip::config::param_fields()[static_cast<std::size_t>(v.index)].get(f.config));
}
