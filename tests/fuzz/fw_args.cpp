// twip-fw's argument parser (platform/linux). The input is argv, arguments separated by
// NUL bytes. Property: parse_fw_args returns, or throws one FwUsageError of one line;
// never anything else.
#include <cmath>

#include "fuzz_input.hpp"
#include "one_line_error.hpp"
#include "platform/linux/fw_args.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const platform::FwArgs a = platform::parse_fw_args(fuzz::split_args(data, size));
    TWIP_FUZZ_CHECK(a.rate_hz > 0);
  } catch (const platform::FwUsageError& e) {
    TWIP_FUZZ_CHECK(fuzz::single_line(e.what()));
  }
  return 0;
}
