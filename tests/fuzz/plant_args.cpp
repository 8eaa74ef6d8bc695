// twip-plant's argument parser (platform/linux). The input is argv, arguments separated by
// NUL bytes. Property: parse_plant_args returns, or throws one PlantUsageError of one line;
// never anything else.
#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "platform/linux/plant_args.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const platform::PlantArgs a = platform::parse_plant_args(fuzz::split_args(data, size));
    TWIP_FUZZ_CHECK(a.help || !a.scenario_file.empty());
  } catch (const platform::PlantUsageError& e) {
    TWIP_FUZZ_CHECK(fuzz::single_line(e.what()));
  }
  return 0;
}
