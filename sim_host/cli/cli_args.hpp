#pragma once
// The command line of twip-sim. Parsing never exits: bad input throws UsageError with a
// one-line message, and main() turns it into exit code 2.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_host/cli/study.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Options shared by the study and `run`.
struct StudyArgs {
  std::string out_dir = "out";
  ScenarioOverrides overrides;
  bool plots = true;  // --no-plots: skip the matplotlib step
  bool animate = false;  // --animate: a GIF per scenario of its best controller's run
};

struct RunArgs {
  std::string scenario_file;
  std::optional<ControllerChoice> controller;  // overrides [controller] kind
  bool all_controllers = false;                // --controller all: lqr smc smc-epe smc-epe-plus
};

// `animate RUN.csv`: the run log as a GIF (sim_host/report/animate.py).
struct AnimateArgs {
  std::string log;
  std::string out;     // empty: RUN.gif beside the log
  double fps = 10.0;   // frames per simulated second
};

enum class CliCommand { kStudy, kDemo, kHelp, kRun, kAnimate };

struct CliArgs {
  CliCommand command = CliCommand::kStudy;
  StudyArgs study;
  RunArgs run;
  AnimateArgs animate;
};

CliArgs parse_cli(const std::vector<std::string>& args);  // args without argv[0]
const char* usage_text();

}  // namespace twip::sim
