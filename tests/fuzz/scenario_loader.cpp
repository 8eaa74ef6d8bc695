// The TOML scenario loader (sim_host/scenario) on text in memory (parse_scenario, the
// function load_scenario calls after reading the file). Property: it either returns a
// scenario that passes every validator and lies inside the physical envelope, or throws
// one ScenarioError of one line naming file, line and key; never anything else, and in
// bounded time (libFuzzer's -timeout catches a hang).
#include <cmath>
#include <cstdio>
#include <string_view>

#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "sim_host/plant/terrain.hpp"
#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

using namespace twip;

namespace {
constexpr const char* kFile = "fuzz.toml";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sim::Scenario s;
  try {
    s = sim::parse_scenario(text, kFile);
  } catch (const sim::ScenarioError& e) {
    fuzz::check_scenario_error(e.what(), kFile);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fuzz::property_failed("only ScenarioError escapes the loader", __FILE__, __LINE__);
  }
  TWIP_FUZZ_CHECK(s.plant.robot.validate() == nullptr);
  TWIP_FUZZ_CHECK(s.sensors.validate() == nullptr);
  TWIP_FUZZ_CHECK(sim::terrain_violation(s.plant.terrain, s.plant.robot.r).empty());
  TWIP_FUZZ_CHECK(s.run.duration_s >= s.plant.tick_s && std::isfinite(s.run.duration_s));
  TWIP_FUZZ_CHECK(sim::envelope_violation(s).ok());
  return 0;
}
