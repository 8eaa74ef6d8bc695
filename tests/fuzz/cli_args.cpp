// twip-sim's argument parser (sim_host/cli). The input is argv, arguments separated by NUL
// bytes. Property: parse_cli returns arguments within their documented ranges, or throws
// one UsageError of one line; never anything else.
#include <cmath>

#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "sim_host/cli/cli_args.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sim::CliArgs cli;
  try {
    cli = sim::parse_cli(fuzz::split_args(data, size));
  } catch (const sim::UsageError& e) {
    TWIP_FUZZ_CHECK(fuzz::single_line(e.what()));
    return 0;
  }
  const sim::ScenarioOverrides& o = cli.study.overrides;
  if (o.duration_s) TWIP_FUZZ_CHECK(std::isfinite(*o.duration_s) && *o.duration_s > 0.0);
  if (o.planar_torque_limit_nm) TWIP_FUZZ_CHECK(std::isfinite(*o.planar_torque_limit_nm) && *o.planar_torque_limit_nm > 0.0);
  if (cli.command == sim::CliCommand::kRun) TWIP_FUZZ_CHECK(!cli.run.scenario_file.empty());
  TWIP_FUZZ_CHECK(!cli.study.out_dir.empty());
  return 0;
}
