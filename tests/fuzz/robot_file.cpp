// The robot-file loader (sim_host/scenario/robot_file.hpp) on text in memory. Property: it
// either returns a configuration the firmware accepts whole (config::validate, every field
// in its table range, and Params that FirmwareApp accepts), or throws one ScenarioError of
// one line naming file, line and key; never anything else.
#include <cstdio>
#include <string_view>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/param_table.hpp"
#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/scenario/scenario_error.hpp"

using namespace twip;

namespace {
constexpr const char* kFile = "fuzz.toml";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sim::RobotFile f;
  try {
    f = sim::parse_robot_file(text, kFile);
  } catch (const sim::ScenarioError& e) {
    fuzz::check_scenario_error(e.what(), kFile);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fuzz::property_failed("only ScenarioError escapes the robot-file loader", __FILE__, __LINE__);
  }
  TWIP_FUZZ_CHECK(config::validate(f.config) == nullptr);
  for (const config::ParamField& p : config::param_fields())
    TWIP_FUZZ_CHECK(config::check_field(p, p.get(f.config)) == config::SetResult::kOk);
  TWIP_FUZZ_CHECK(config::firmware_app_params(f.config, ControlLoop::kDefaultDt).validate() == nullptr);
  TWIP_FUZZ_CHECK(f.robot.validate() == nullptr);
  return 0;
}
