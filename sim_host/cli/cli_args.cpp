#include "sim_host/cli/cli_args.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/scenario/scenario_error.hpp"

namespace twip::sim {

namespace {

// "--name VALUE" or "--name=VALUE"; returns true when args[i] is this option.
bool take_option(const std::vector<std::string>& args, std::size_t& i, const std::string& name,
                 std::string& value) {
  const std::string& a = args[i];
  if (a == name) {
    if (i + 1 >= args.size() || args[i + 1].empty() || args[i + 1].starts_with("--"))
      throw UsageError("option '" + name + "' needs a value");
    value = args[++i];
    return true;
  }
  if (a.starts_with(name + "=")) {
    value = a.substr(name.size() + 1);
    if (value.empty()) throw UsageError("option '" + name + "' needs a value");
    return true;
  }
  return false;
}

uint64_t parse_seed(const std::string& value) {
  uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
  if (ec != std::errc{} || end != value.data() + value.size() ||
      seed > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    throw UsageError("option '--seed' needs a non-negative integer, got '" + value + "'");
  return seed;
}

double parse_positive(const std::string& name, const std::string& value, double max) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc{} || end != value.data() + value.size() || !std::isfinite(v) || !(v > 0.0) || v > max)
    throw UsageError("option '" + name + "' needs a number in (0, " + std::to_string(static_cast<int>(max)) +
                     "], got '" + value + "'");
  return v;
}

// The options the study and `run` share; true when args[i] was one of them.
bool take_study_option(const std::vector<std::string>& args, std::size_t& i, StudyArgs& s) {
  std::string value;
  if (args[i] == "--no-plots") {
    s.plots = false;
    return true;
  }
  if (args[i] == "--animate") {
    s.animate = true;
    return true;
  }
  if (args[i] == "--oracle-slope") {
    s.overrides.oracle_slope = true;
    return true;
  }
  if (take_option(args, i, "--out", value)) {
    s.out_dir = value;
  } else if (take_option(args, i, "--seed", value)) {
    s.overrides.seed = parse_seed(value);
  } else if (take_option(args, i, "--robot", value)) {
    try {
      s.overrides.robot = load_robot_file(value);
    } catch (const ScenarioError& e) {
      throw UsageError(std::string("--robot: ") + e.what());  // the file's own line, exit 2
    }
  } else if (take_option(args, i, "--torque-limit", value)) {
    s.overrides.planar_torque_limit_nm = parse_positive("--torque-limit", value, 1000.0);
  } else if (take_option(args, i, "--duration", value)) {
    s.overrides.duration_s = parse_positive("--duration", value, 3600.0);
  } else if (take_option(args, i, "--plant", value)) {
    if (value == "mujoco") {
      s.overrides.plant_model = DynamicsModel::kMujoco;
    } else if (value == "terrain") {
      s.overrides.plant_model = DynamicsModel::kTerrain;
    } else if (value == "paper") {
      s.overrides.plant_model = DynamicsModel::kPaper;
    } else {
      throw UsageError("option '--plant' needs terrain, paper or mujoco, got '" + value + "'");
    }
  } else {
    return false;
  }
  return true;
}

void reject(const std::string& a) {
  if (a == "--help" || a == "-h") throw UsageError("'--help' goes alone: twip-sim --help");
  if (a.starts_with("-") && a != "-") throw UsageError("unknown option '" + a + "' (see twip-sim --help)");
}

CliArgs parse_run(const std::vector<std::string>& args) {
  CliArgs cli;
  cli.command = CliCommand::kRun;
  bool have_file = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string value;
    if (take_study_option(args, i, cli.study)) continue;
    if (take_option(args, i, "--controller", value)) {
      if (value == "all") {
        cli.run.all_controllers = true;
        continue;
      }
      cli.run.controller = controller_from_name(value);
      if (!cli.run.controller)
        throw UsageError("unknown controller '" + value + "' (expected all or one of " + controller_choice_names() + ")");
      continue;
    }
    reject(args[i]);
    if (have_file) throw UsageError("unexpected argument '" + args[i] + "': 'run' takes one scenario file");
    if (args[i].empty()) throw UsageError("'run' needs a scenario file, got an empty argument");
    cli.run.scenario_file = args[i];
    have_file = true;
  }
  if (!have_file) throw UsageError("'run' needs a scenario file: twip-sim run FILE.toml");
  return cli;
}

CliArgs parse_animate(const std::vector<std::string>& args) {
  CliArgs cli;
  cli.command = CliCommand::kAnimate;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string value;
    if (take_option(args, i, "--out", value)) {
      cli.animate.out = value;
      continue;
    }
    if (take_option(args, i, "--fps", value)) {
      cli.animate.fps = parse_positive("--fps", value, 60.0);
      continue;
    }
    reject(args[i]);
    if (!cli.animate.log.empty()) throw UsageError("unexpected argument '" + args[i] + "': 'animate' takes one run log");
    cli.animate.log = args[i];
  }
  if (cli.animate.log.empty()) throw UsageError("'animate' needs a run log: twip-sim animate RUN.csv");
  return cli;
}

int parse_count(const std::string& name, const std::string& value, int max) {
  int n = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc{} || end != value.data() + value.size() || n < 1 || n > max)
    throw UsageError("option '" + name + "' needs a whole number in [1, " + std::to_string(max) + "], got '" + value + "'");
  return n;
}

CliArgs parse_sweep(const std::vector<std::string>& args) {
  CliArgs cli;
  cli.command = CliCommand::kSweep;
  bool have_file = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string value;
    if (args[i] == "--no-plots") {
      cli.sweep.plots = false;
    } else if (args[i] == "--oracle-slope") {
      cli.sweep.oracle_slope = true;
    } else if (take_option(args, i, "--out", value)) {
      cli.sweep.out_dir = value;
    } else if (take_option(args, i, "--jobs", value)) {
      cli.sweep.jobs = parse_count("--jobs", value, 1024);
    } else if (take_option(args, i, "--cases", value)) {
      cli.sweep.cases = parse_count("--cases", value, 100000);
    } else if (take_option(args, i, "--seed", value)) {
      cli.sweep.seed = parse_seed(value);
    } else {
      reject(args[i]);
      if (have_file) throw UsageError("unexpected argument '" + args[i] + "': 'sweep' takes one sweep file");
      cli.sweep.sweep_file = args[i];
      have_file = true;
    }
  }
  if (!have_file) throw UsageError("'sweep' needs a sweep file: twip-sim sweep FILE.toml");
  return cli;
}

CliArgs parse_faults(const std::vector<std::string>& args) {
  CliArgs cli;
  cli.command = CliCommand::kFaults;
  bool have_file = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string value;
    if (take_option(args, i, "--out", value)) {
      cli.faults.out_dir = value;
    } else if (take_option(args, i, "--runs", value)) {
      cli.faults.runs = parse_count("--runs", value, 100000);
    } else if (take_option(args, i, "--seed", value)) {
      cli.faults.seed = parse_seed(value);
    } else if (take_option(args, i, "--duration", value)) {
      cli.faults.duration_s = parse_positive("--duration", value, 3600.0);
    } else {
      reject(args[i]);
      if (have_file) throw UsageError("unexpected argument '" + args[i] + "': 'faults' takes one scenario file");
      cli.faults.scenario_file = args[i];
      have_file = true;
    }
  }
  if (!have_file) throw UsageError("'faults' needs a scenario file: twip-sim faults FILE.toml");
  return cli;
}

}  // namespace

CliArgs parse_cli(const std::vector<std::string>& args) {
  CliArgs cli;
  if (args.empty()) return cli;
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    if (args.size() > 1) throw UsageError("'--help' takes no arguments");
    cli.command = CliCommand::kHelp;
    return cli;
  }
  if (args[0] == "run") return parse_run(args);
  if (args[0] == "animate") return parse_animate(args);
  if (args[0] == "sweep") return parse_sweep(args);
  if (args[0] == "faults") return parse_faults(args);
  if (args[0] == "demo") {
    if (args.size() > 1) throw UsageError("'demo' takes no arguments");
    cli.command = CliCommand::kDemo;
    return cli;
  }
  if (!args[0].starts_with("-")) throw UsageError("unknown command '" + args[0] + "' (see twip-sim --help)");
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (take_study_option(args, i, cli.study)) continue;
    reject(args[i]);
    throw UsageError("unexpected argument '" + args[i] + "' (see twip-sim --help)");
  }
  return cli;
}

std::string usage_text() {
  return "usage: twip-sim [OPTIONS]          the default study (below)\n"
         "       twip-sim run FILE.toml [--controller NAME|all] [OPTIONS]\n"
         "       twip-sim animate RUN.csv [--out FILE.gif] [--fps N]\n"
         "       twip-sim sweep FILE.toml [--out DIR] [--jobs N] [--cases N] [--seed N] [--oracle-slope]\n"
         "                  [--no-plots]\n"
         "       twip-sim faults FILE.toml [--runs N] [--seed N] [--duration S] [--out DIR]\n"
         "       twip-sim demo              plant demo: zero torque on the paper's terrains\n"
         "       twip-sim --help\n"
         "\n"
         "The default study runs every controller kind (" + std::string(kControllerKindNames) + ") on paper-sine,\n"
         "paper-piecewise, slope-updown and turn-sine (sim_host/scenarios), with the firmware's\n"
         "ControlLoop in the loop, prints the comparison table and writes OUT/:\n"
         "  <scenario>/<controller>.csv  one row per 1 ms tick (DESIGN.md section 5 layout)\n"
         "  summary.json                 the metrics of every run\n"
         "  <scenario>/*.png             plots (needs /usr/bin/python3 with matplotlib)\n"
         "  report.md                    the table, the plots and a reading of the result\n"
         "run   the same for one scenario file, with the file's controller, NAME, or all of them.\n"
         "  --controller NAME  " + controller_choice_names() + " (none: zero torque), or all\n"
         "sweep the robustness sweep of a sweep file (sim_host/scenarios/sweeps/robustness.toml):\n"
         "  random grounds and perturbations, every controller on every case, on --jobs threads\n"
         "  (default: one per core); writes DIR (default out/sweep): sweep.json, runs.csv,\n"
         "  report.md, plots, and cases/case-NNNN.toml (each re-runs with twip-sim run).\n"
         "  --cases N and --seed N override the file's [sweep] cases and seed; --oracle-slope\n"
         "  runs every case with the true slope (below).\n"
         "faults the randomized fault campaign: --runs N (default 200) runs of FILE, each with\n"
         "  1-3 random [[fault]] entries drawn from --seed N (default 1); counts the runs that kept\n"
         "  balancing, that ended in FAULT with zero torque and idle drivers, and those that did\n"
         "  neither, whose scenario files it writes to DIR (default out/faults)/cases/.\n"
         "\n"
         "OPTIONS\n"
         "  --out DIR          output directory (default: out)\n"
         "  --seed N           overrides [run] seed (sensor noise)\n"
         "  --robot FILE       a robot file (robots/*.toml) replaces every scenario's robot, plant\n"
         "                     and firmware alike, with gains derived for it: the study for your robot\n"
         "  --torque-limit NM  the PLANAR torque budget, the sum of both motors: each motor\n"
         "                     is limited to NM/2 (default 38 = 2 x 19 N m). --torque-limit 19\n"
         "                     is the paper's 19 N m read as the whole robot's budget.\n"
         "  --duration S       overrides [run] duration (simulated seconds)\n"
         "  --plant MODEL      overrides [plant] model: terrain, paper or mujoco (the MuJoCo\n"
         "                     plant, sim_host/mujoco/README.md)\n"
         "  --no-plots         skip the plots\n"
         "  --animate          also a GIF per scenario of its lqr-epe run (or its\n"
         "                     first controller's): OUT/<scenario>/<controller>.gif\n"
         "animate  a run log (any twip-sim or twip-plant CSV) as a GIF: the wheel and body to\n"
         "         scale on the ground, true and estimated slope; default RUN.gif, 10 fps\n"
         "  --oracle-slope     diagnostic: the controllers get the true slope under the wheel\n"
         "                     instead of the EKF's estimate ([controller] oracle_slope = true)\n"
         "\n"
         "Errors are measured after a 2 s start window (see out/report.md).\n"
         "exit status: 0 done, 2 bad input (one line on stderr says what), 1 internal error\n";
}

}  // namespace twip::sim
