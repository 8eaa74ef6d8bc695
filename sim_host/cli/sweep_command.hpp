#pragma once
// `twip-sim sweep FILE.toml`: load the sweep file, run it (sim_host/sweep), write its outputs
// and plots, print the per-controller summary. A progress line on stderr when it is a terminal.

#include <iosfwd>
#include <string>

#include "sim_host/cli/cli_args.hpp"

namespace twip::sim {

// Throws ScenarioError (bad sweep file or case) and std::runtime_error (output not writable).
void run_sweep_command(const SweepArgs& args, const std::string& command, std::ostream& out);

}  // namespace twip::sim
