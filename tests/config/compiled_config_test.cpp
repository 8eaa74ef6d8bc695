// The configuration images are built with: the checked-in header is what twip-robot-header
// makes of robots/wip-bot.toml today (stale otherwise), and it decodes to that file's config.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "firmware/config/compiled_config.hpp"
#include "firmware/config/param_table.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/tools/robot_header/robot_header.hpp"

namespace {
std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("GIVEN robots/wip-bot.toml WHEN twip-robot-header writes its header THEN it is the checked-in one") {
  const twip::sim::RobotFile f = twip::sim::load_robot_file(TWIP_SOURCE_DIR "/robots/wip-bot.toml");
  const std::string want = twip::sim::robot_header_text(f, "robots/wip-bot.toml");
  const std::string have = read(TWIP_SOURCE_DIR "/firmware/config/generated/wip_bot.hpp");
  // Stale: cmake --build build/host --target wip_bot_header
  CHECK_MESSAGE(have == want, "firmware/config/generated/wip_bot.hpp is stale: run cmake --build build/host --target wip_bot_header");
}

TEST_CASE("GIVEN the compiled-in header WHEN decoded THEN it is robots/wip-bot.toml's config, accepted whole") {
  const twip::config::CompiledConfig c = twip::config::compiled_config();
  REQUIRE(c.error == nullptr);
  CHECK(std::string(c.source) == "robots/wip-bot.toml");
  const twip::sim::RobotFile f = twip::sim::load_robot_file(TWIP_SOURCE_DIR "/robots/wip-bot.toml");
  for (const twip::config::ParamField& p : twip::config::param_fields()) {
    INFO(p.name);
    CHECK(p.get(c.config) == p.get(f.config));
  }
}

TEST_CASE("GIVEN the heavier robot's file WHEN its header is generated THEN it holds the CARE gains, not the paper's") {
  const twip::sim::RobotFile f = twip::sim::load_robot_file(TWIP_SOURCE_DIR "/robots/heavy-tall.toml");
  const std::string text = twip::sim::robot_header_text(f, "robots/heavy-tall.toml");
  CHECK(text.find("31.552f,  // robot.m_b (kg)") != std::string::npos);
  CHECK(text.find("156.03365f,  // gains.lqr_k1") == std::string::npos);
  CHECK(text.find("LQR derived by CARE") != std::string::npos);
}

TEST_CASE("GIVEN the parameter table WHEN written as markdown THEN README.md holds it as it is today") {
  const std::string readme = read(TWIP_SOURCE_DIR "/README.md");
  const std::string begin = "<!-- parameter-table:begin -->\n", end = "<!-- parameter-table:end -->";
  const std::size_t a = readme.find(begin), b = readme.find(end);
  REQUIRE_MESSAGE(a != std::string::npos, "README.md has no parameter table markers");
  REQUIRE(b != std::string::npos);
  const std::string have = readme.substr(a + begin.size(), b - a - begin.size());
  CHECK_MESSAGE(have == twip::sim::parameter_table_markdown(),
                "README.md's parameter table is stale: paste the output of twip-robot-header --table");
  // Every row of the table is in it.
  for (const twip::config::ParamField& f : twip::config::param_fields()) {
    const std::string name(f.name);
    const std::size_t dot = name.rfind('.');
    CHECK(have.find("`[" + name.substr(0, dot) + "] " + name.substr(dot + 1) + "`") != std::string::npos);
  }
}
