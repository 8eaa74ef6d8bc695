// twip-plant's argument parser (sim_host/plant_cli). The input is argv, arguments separated by
// NUL bytes. Property: parse_plant_args returns, or throws one PlantUsageError of one line;
// never anything else.
#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "sim_host/plant_cli/plant_args.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const sim::PlantArgs a = sim::parse_plant_args(fuzz::split_args(data, size));
    TWIP_FUZZ_CHECK(a.help || !a.scenario_file.empty());
  } catch (const sim::PlantUsageError& e) {
    TWIP_FUZZ_CHECK(fuzz::single_line(e.what()));
  }
  return 0;
}
