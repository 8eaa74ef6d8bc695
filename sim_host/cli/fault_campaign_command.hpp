#pragma once
// `twip-sim faults FILE.toml`: the randomized fault campaign (sim_host/bus/fault_campaign.hpp)
// on one scenario; prints the counts and writes the `neither` cases as scenario files.

#include <ostream>
#include <string>

#include "sim_host/cli/cli_args.hpp"

namespace twip::sim {

// Returns the exit status: 0 when no case is `neither`, 3 otherwise (ScenarioError escapes).
int run_faults_command(const FaultsArgs& args, const std::string& command, std::ostream& out);

}  // namespace twip::sim
