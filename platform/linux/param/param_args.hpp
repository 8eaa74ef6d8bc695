#pragma once
// twip-param's command line. Parsing never exits: bad input throws ParamUsageError with one
// line (main prints it and exits 2).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_host/scenario/one_line.hpp"

namespace twip::platform {

class ParamUsageError : public std::runtime_error {
 public:
  explicit ParamUsageError(const std::string& what) : std::runtime_error(sim::one_line(what)) {}
};

enum class ParamCommand { kList, kGet, kSet, kSave, kReset, kDump, kLoad };

struct ParamArgs {
  std::string bus = "udp:127.0.0.1:0,peer=127.0.0.1:11899";  // --bus URL (can_bus_url.hpp)
  uint32_t timeout_ms = 1000;  // --timeout-ms: wait for each answer
  ParamCommand command = ParamCommand::kList;
  std::string name;   // get, set: the parameter
  std::string value;  // set: its new value (a choice by name or number)
  std::string file;   // load: the robot-file TOML
  bool help = false;
};

ParamArgs parse_param_args(const std::vector<std::string>& args);  // without argv[0]
const char* param_usage();

}  // namespace twip::platform
