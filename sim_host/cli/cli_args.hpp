#pragma once
// The command line of twip-sim. Parsing never exits: bad input throws UsageError with a
// one-line message, and main() turns it into exit code 2.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_host/cli/study.hpp"
#include "sim_host/scenario/one_line.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

// One line whatever the arguments hold (an argument may contain a newline).
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(sim::one_line(what)) {}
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
  bool all_controllers = false;                // --controller all: every kind (study_controllers)
};

// `animate RUN.csv`: the run log as a GIF (sim_host/report/animate.py).
struct AnimateArgs {
  std::string log;
  std::string out;     // empty: RUN.gif beside the log
  double fps = 10.0;   // frames per simulated second
};

struct SweepArgs {
  std::string sweep_file;
  std::string out_dir = "out/sweep";
  int jobs = 0;                  // --jobs N: threads (0 = one per core)
  std::optional<int> cases;      // --cases N: overrides [sweep] cases
  std::optional<uint64_t> seed;  // --seed N: overrides [sweep] seed
  bool oracle_slope = false;     // --oracle-slope: [sweep] oracle_slope = true
  bool plots = true;
};

// `faults FILE.toml`: the randomized fault campaign (sim_host/bus/fault_campaign.hpp).
struct FaultsArgs {
  std::string scenario_file;
  std::string out_dir = "out/faults";
  int runs = 200;                    // --runs N
  uint64_t seed = 1;                 // --seed N
  std::optional<double> duration_s;  // --duration S: overrides [run] duration
};

enum class CliCommand { kStudy, kDemo, kHelp, kRun, kAnimate, kSweep, kFaults };

struct CliArgs {
  CliCommand command = CliCommand::kStudy;
  StudyArgs study;
  RunArgs run;
  AnimateArgs animate;
  SweepArgs sweep;
  FaultsArgs faults;
};

CliArgs parse_cli(const std::vector<std::string>& args);  // args without argv[0]
std::string usage_text();

}  // namespace twip::sim
