// The [[command]] entries of a scenario or a twip-teleop --script file
// (sim_host/scenario/operator_timeline), on TOML text in memory: read_operator_timeline, as
// both load_scenario and load_operator_script call it. Property: it returns a timeline of
// at least one step, times finite, non-negative and strictly increasing, speeds and yaw
// rates within the drive frame's range, requests defined ones; or it throws one
// ScenarioError line naming file, line and key (or malformed TOML); nothing else escapes.
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "firmware/protocol/drive_command.hpp"
#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "sim_host/scenario/operator_timeline.hpp"
#include "sim_host/scenario/scenario_error.hpp"

using namespace twip;

namespace {
constexpr const char* kFile = "fuzz.toml";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  toml::table doc;
  try {
    doc = toml::parse(text, std::string_view(kFile));
  } catch (const toml::parse_error&) {
    return 0;  // the TOML parser's own (the loaders make one line of it)
  }
  sim::OperatorTimeline t;
  try {
    sim::TomlFields root(kFile, "", doc);
    t = sim::read_operator_timeline(root);
  } catch (const sim::ScenarioError& e) {
    fuzz::check_scenario_error(e.what(), kFile);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fuzz::property_failed("only ScenarioError escapes the timeline reader", __FILE__, __LINE__);
  }
  TWIP_FUZZ_CHECK(!t.steps.empty());
  double last = -1.0;
  for (const sim::OperatorStep& s : t.steps) {
    TWIP_FUZZ_CHECK(std::isfinite(s.t_s) && s.t_s >= 0.0 && s.t_s > last);
    last = s.t_s;
    TWIP_FUZZ_CHECK(std::fabs(s.speed_mps) <= protocol::kMaxDriveSpeedMps);
    TWIP_FUZZ_CHECK(std::fabs(s.yaw_rate_radps) <= protocol::kMaxDriveYawRateRadps);
    TWIP_FUZZ_CHECK(static_cast<uint8_t>(s.request) <= static_cast<uint8_t>(protocol::OperatorRequest::kReset));
  }
  return 0;
}
