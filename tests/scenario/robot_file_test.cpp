// Robot files (robots/*.toml) read through the parameter table: the shipped file is the
// compiled-in default, gains are derived for a robot that differs, and every mistake is one
// line naming file, line and key.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/control/sliding_surface.hpp"
#include "scenario_files.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

using twip::config::FirmwareConfig;
using twip::config::ParamField;
using twip::sim::load_robot_file;
using twip::sim::parse_robot_file;
using twip::sim::RobotFile;
using twip::sim::ScenarioError;

namespace {

const std::string kRobots = TWIP_ROBOT_DIR;

std::string wip_bot_text() {
  std::ifstream in(kRobots + "/wip-bot.toml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// what() of the ScenarioError parsing `text` throws, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    (void)parse_robot_file(text, "my.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// `text` with the first line starting with `from` replaced by `to` ("" deletes it).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find("\n" + from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - (to.empty() ? 0 : 1), to);
  return text;
}

}  // namespace

TEST_CASE("GIVEN robots/wip-bot.toml WHEN loaded THEN every field equals the compiled-in default") {
  const RobotFile f = load_robot_file(kRobots + "/wip-bot.toml");
  const FirmwareConfig compiled;
  for (const ParamField& p : twip::config::param_fields()) {
    INFO(p.name);
    CHECK(p.get(f.config) == p.get(compiled));
  }
  CHECK_FALSE(f.lqr_given);
  CHECK_FALSE(f.surface_given);
  CHECK(f.robot.m_b == 26.293);  // the plant's copy keeps the file's digits in double
}

TEST_CASE("GIVEN the heavier, taller robot file WHEN loaded THEN its gains are designed for it") {
  const RobotFile f = load_robot_file(kRobots + "/heavy-tall.toml");
  CHECK(f.config.robot.m_b == doctest::Approx(31.552f));
  // THEN the LQR set is the CARE tool's for this robot, not the paper's
  CHECK(f.config.gains.lqr == twip::lqr::balance_gain_for(f.config.robot));
  CHECK(f.config.gains.lqr != FirmwareConfig{}.gains.lqr);
  // AND the sliding surface is the one with the paper's zero dynamics on this robot
  const twip::SurfaceGains s = twip::surface_for_robot(f.config.robot);
  CHECK(f.config.gains.surface.c2 == s.c2);
  CHECK(f.config.gains.surface.c2 != FirmwareConfig{}.gains.surface.c2);
  CHECK(twip::config::validate(f.config) == nullptr);
}

TEST_CASE("GIVEN a robot file with a mistake WHEN parsed THEN one line names file, line and key") {
  const std::string good = wip_bot_text();
  REQUIRE(error_of(good).empty());
  struct Case {
    std::string text;
    std::string names;
  };
  for (const Case& c : {
           Case{edited(good, "m_b = ", ""), "my.toml:5: key 'robot.m_b': missing"},
           Case{edited(good, "m_b = ", "m_b = 0.5"), "key 'robot.m_b': 0.5: must be within [1, 1000] kg"},
           Case{edited(good, "m_b = ", "m_b = \"heavy\""), "key 'robot.m_b'"},
           Case{edited(good, "tilt_limit = ", "tilt_limt = 0.8"), "key 'supervisor.tilt_limt'"},
           Case{edited(good, "node_id = 2", "node_id = 1"), "motor.right.node_id: both drivers on node 1"},
           Case{edited(good, "direction = -1", "direction = 0"), "key 'motor.right.direction'"},
           Case{edited(good, "encoder_cpr = 8192", "encoder_cpr = 8192.5"), "key 'motor.left.encoder_cpr'"},
           Case{edited(good, "kind = ", "kind = \"pid\""), "unknown value 'pid' (expected one of lqr, smc, smc-epe, lqr-epe)"},
           Case{edited(good, "phi = ", "phi = 0.5\nlqr_k1 = 150"), "give all of lqr_k1..lqr_k4, or none"},
           Case{edited(good, "phi = ", "phi = 0.5\nc1 = 15\nc2 = 1\nc3 = 0.5"), "gains.c2 = 1: must exceed"},
           Case{edited(good, "tilt_limit = ", "tilt_limit = 0.2"), "supervisor.balance_entry must be below"},
           Case{good + "\n[wheels]\nsize = 1\n", "key 'wheels'"},
           Case{"[robot\n", "my.toml:1: malformed TOML"},
       }) {
    const std::string msg = error_of(c.text);
    INFO("message: " << msg);
    CHECK(msg.find(c.names) != std::string::npos);
    CHECK(msg.rfind("my.toml", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
  }
}

TEST_CASE("GIVEN given gains WHEN loaded THEN they are used as written, not derived") {
  const std::string text =
      edited(wip_bot_text(), "phi = ", "phi = 0.5\nlqr_k1 = 170\nlqr_k2 = 45\nlqr_k3 = 6\nlqr_k4 = 5.5");
  const RobotFile f = parse_robot_file(text, "my.toml");
  CHECK(f.lqr_given);
  CHECK(f.config.gains.lqr == std::array<float, 4>{170.0f, 45.0f, 6.0f, 5.5f});
}

TEST_CASE("GIVEN a scenario naming a robot file WHEN loaded THEN plant and firmware take it, [robot] keys override") {
  const std::string dir = TWIP_SCENARIO_DIR;
  const twip::sim::Scenario s = twip::sim::load_scenario(dir + "/heavy-tall-sine.toml");
  CHECK(s.plant.robot.m_b == 31.552);
  CHECK(s.firmware_robot.l_c == 0.3544);
  const auto p = twip::sim::FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr);
  CHECK(p.loop.controllers.lqr.gain == twip::lqr::balance_gain_for(s.firmware_robot.as<float>()));

  // WHEN another scenario names the file (an absolute path here) and overrides m_b
  const std::string rest =
      "[terrain]\nkind = \"flat\"\n[initial]\nx = 0\ntheta_b = 0.1\n[reference]\nspeed = 0\n"
      "[controller]\nkind = \"lqr\"\n[run]\nduration = 1\nseed = 1\n";
  const std::string path = twip::test::write_file(
      "override.toml", "[robot]\nfile = \"" + kRobots + "/heavy-tall.toml\"\nm_b = 40\n" + rest);
  const twip::sim::Scenario o = twip::sim::load_scenario(path);
  CHECK(o.plant.robot.m_b == 40.0);
  CHECK(o.plant.robot.l_c == 0.3544);
  CHECK(o.firmware_robot.m_b == 40.0);

  // AND a missing robot file is one error naming it
  std::string what;
  try {
    (void)twip::sim::parse_scenario("[robot]\nfile = \"nowhere.toml\"\n" + rest, "s.toml");
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  INFO(what);
  CHECK(what.find("nowhere.toml: cannot open robot file") != std::string::npos);
}

TEST_CASE("GIVEN a robot file with the deprecated controller name WHEN loaded THEN it runs lqr-epe") {
  const std::string text = edited(wip_bot_text(), "kind = ", "kind = \"smc-epe-plus\"");
  CHECK(parse_robot_file(text, "my.toml").config.controller == twip::ControllerKind::kLqrEpe);
  const std::string now = edited(wip_bot_text(), "kind = ", "kind = \"lqr-epe\"");
  CHECK(parse_robot_file(now, "my.toml").config.controller == twip::ControllerKind::kLqrEpe);
}

TEST_CASE("GIVEN a robot file with ODrive 0.5 drivers WHEN loaded THEN the firmware's drivers speak 0.5, and the in-process plant's emulate it") {
  const std::string text = edited(wip_bot_text(), "odrive = ", "odrive = \"0.5\"");
  const RobotFile f = parse_robot_file(text, "v3.toml");
  CHECK(f.config.odrive == twip::protocol::odrive::Generation::k05);
  CHECK(twip::config::firmware_app_params(f.config, twip::ControlLoop::kDefaultDt).motors.generation ==
        twip::protocol::odrive::Generation::k05);
  CHECK(error_of(edited(wip_bot_text(), "odrive = ", "odrive = \"0.7\"")).find("unknown value '0.7' (expected one of 0.5, 0.6)") !=
        std::string::npos);
}

// Found by fuzz_robot_file (tests/fuzz/crashes/robot_file/): a robot the CARE solver finds no
// design for was an error line without a line and key.
TEST_CASE("GIVEN a robot with no LQR design WHEN its file is loaded THEN the error names the file's [robot] line") {
  std::string text = edited(wip_bot_text(), "m_b = ", "m_b = 95.293");
  text = edited(text, "r = ", "r = 0.907");
  text = edited(text, "l_c = ", "l_c = 1.2");
  const std::string msg = error_of(text);
  INFO(msg);
  CHECK(msg.rfind("my.toml:5: key 'robot': no LQR design for this robot", 0) == 0);
}
