// twip-fw's and twip-plant's file flags: an empty name is a one-line usage error, never
// taken as "not given".
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "platform/linux/fw_args.hpp"
#include "sim_host/plant_cli/plant_args.hpp"

using namespace twip::platform;
using twip::sim::parse_plant_args;
using twip::sim::PlantUsageError;

namespace {

template <typename Error, typename Parse>
std::string error_of(Parse parse, const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("GIVEN twip-fw WHEN --scenario, --log or --candump is given an empty name THEN a one-line usage error names the flag") {
  for (const std::string flag : {"--scenario", "--log", "--candump"}) {
    CAPTURE(flag);
    CHECK(error_of<FwUsageError>(parse_fw_args, {flag, ""}) == flag + ": needs a file name, got an empty one");
  }
  // AND a real name is still taken
  CHECK(parse_fw_args({"--log", "fw.csv"}).log_file == "fw.csv");
}

TEST_CASE("GIVEN twip-plant WHEN --scenario, --log or --candump is given an empty name THEN a one-line usage error names the flag") {
  for (const std::string flag : {"--scenario", "--log", "--candump"}) {
    CAPTURE(flag);
    CHECK(error_of<PlantUsageError>(parse_plant_args, {"x.toml", flag, ""}) == flag + ": needs a file name, got an empty one");
  }
  CHECK(parse_plant_args({"x.toml", "--log", "run.csv"}).log_file == "run.csv");
}
