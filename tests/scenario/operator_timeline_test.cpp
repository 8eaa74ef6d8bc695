#include <doctest/doctest.h>

#include <string>

#include "scenario_errors.hpp"
#include "scenario_files.hpp"
#include "sim_host/scenario/operator_timeline.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

using namespace twip::sim;
using twip::protocol::OperatorRequest;
using twip::test::kGoodScenario;
using twip::test::check_names;
using twip::test::error_of;
using twip::test::write_file;

namespace {

int lines_of(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("a scenario without [[command]] arms as soon as the firmware is ready: from t = 0 an arm that waits for arm_ready, at rest") {
  const Scenario s = load_scenario(write_file("default.toml", kGoodScenario));
  REQUIRE(s.commands.steps.size() == 1);
  CHECK(s.commands.steps[0].t_s == 0.0);
  CHECK(s.commands.steps[0].request == OperatorRequest::kArm);
  CHECK(s.commands.steps[0].when_ready);
  for (const auto& st : s.commands.steps) {
    CHECK(st.speed_mps == 0.0);
    CHECK(st.yaw_rate_radps == 0.0);
    CHECK_FALSE(st.silent);
  }
}

TEST_CASE("[[command]] entries load in order and hold from their time to the next") {
  const std::string text = std::string(kGoodScenario) + R"(
[[command]]
time = 0.5
request = "arm"

[[command]]
time = 2
speed = 0.4
yaw_rate = -0.5

[[command]]
time = 3.0
silent = true

[[command]]
time = 4.0
request = "estop"
)";
  const Scenario s = load_scenario(write_file("timeline.toml", text));
  const OperatorTimeline& t = s.commands;
  REQUIRE(t.steps.size() == 4);
  CHECK(t.at(0.49) == nullptr);  // before the first entry the remote sends nothing
  REQUIRE(t.at(0.5) != nullptr);
  CHECK(t.at(0.5)->request == OperatorRequest::kArm);
  CHECK(t.at(1.99)->request == OperatorRequest::kArm);
  CHECK(t.at(2.0)->speed_mps == 0.4);
  CHECK(t.at(2.5)->yaw_rate_radps == -0.5);
  CHECK(t.at(2.5)->request == OperatorRequest::kNone);
  CHECK(t.at(3.5)->silent);
  CHECK(t.at(100.0)->request == OperatorRequest::kEstop);
}

TEST_CASE("bad [[command]] entries are named by file, line and key") {
  const std::string base = kGoodScenario;
  const int first = lines_of(base) + 2;  // the line of "[[command]]"
  check_names("c_speed.toml", base + "\n[[command]]\ntime = 0\nspeed = 2.5\n", first + 2, "command[0].speed",
              "within +-2 m/s");
  check_names("c_yaw.toml", base + "\n[[command]]\ntime = 0\nyaw_rate = -3.5\n", first + 2, "command[0].yaw_rate",
              "within +-3 rad/s");
  check_names("c_req.toml", base + "\n[[command]]\ntime = 0\nrequest = \"fly\"\n", first + 2, "command[0].request",
              "unknown request 'fly'");
  check_names("c_time.toml", base + "\n[[command]]\ntime = 1\n\n[[command]]\ntime = 1\n", first + 4,
              "command[1].time", "later than the previous entry's");
  check_names("c_neg.toml", base + "\n[[command]]\ntime = -1\n", first + 1, "command[0].time", "must not be negative");
  check_names("c_missing.toml", base + "\n[[command]]\nspeed = 0.1\n", first, "command[0].time", "missing");
  check_names("c_unknown.toml", base + "\n[[command]]\ntime = 0\nturbo = true\n", first + 2, "command[0].turbo",
              "unknown key");
  check_names("c_silent.toml", base + "\n[[command]]\ntime = 0\nsilent = 1\n", first + 2, "command[0].silent",
              "expected a boolean");
  check_names("c_table.toml", "command = [1]\n" + base, 1, "command[0]", "expected a table");
}

TEST_CASE("a teleop script is [[command]] entries only") {
  const OperatorTimeline t =
      load_operator_script(write_file("script.toml", "[[command]]\ntime = 0\nrequest = \"arm\"\n"));
  REQUIRE(t.steps.size() == 1);
  CHECK(t.steps[0].request == OperatorRequest::kArm);
  const auto error = [](const std::string& name, const std::string& text) {
    try {
      load_operator_script(write_file(name, text));
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error("s_empty.toml", "").find("key 'command': missing") != std::string::npos);
  CHECK(error("s_extra.toml", "[run]\nduration = 1\n[[command]]\ntime = 0\n").find("key 'run': unknown key") !=
        std::string::npos);
  CHECK(error("s_bad.toml", "[[command]\n").find("malformed TOML") != std::string::npos);
  CHECK(error("s_none.toml", "").find("s_none.toml:1:") != std::string::npos);
  try {
    load_operator_script("/nonexistent/script.toml");
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()).find("cannot open") != std::string::npos);
  }
}
