// twip-sim: the host simulator's command line (usage in cli_args.cpp).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_host/cli/cli_args.hpp"
#include "sim_host/cli/fault_campaign_command.hpp"
#include "sim_host/cli/plant_demo.hpp"
#include "sim_host/cli/study.hpp"
#include "sim_host/cli/study_report.hpp"
#include "sim_host/cli/sweep_command.hpp"
#include "sim_host/report/comparison_table.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace {

using namespace twip::sim;
using Clock = std::chrono::steady_clock;

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

int bad_input(const std::string& message) {
  std::cerr << "twip-sim: " << message << "\n";
  return kExitBadInput;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A progress line on a terminal, once the study has taken more than a second.
StudyProgress terminal_progress(Clock::time_point t0) {
  if (!::isatty(STDERR_FILENO)) return {};
  return [t0](int done, int total, const RunMetrics& last) {
    const double t = seconds_since(t0);
    if (t < 1.0 && done < total) return;
    std::fprintf(stderr, "\rtwip-sim: %d/%d runs (%s/%s) %.1f s%s", done, total, last.scenario.c_str(),
                 last.controller.c_str(), t, done == total ? "\n" : "   ");
    std::fflush(stderr);
  };
}

std::string command_line(int argc, char** argv) {
  std::string s = "twip-sim";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

int study_command(const CliArgs& cli, const std::string& command) {
  StudySpec spec;
  if (cli.command == CliCommand::kRun) {
    Scenario s = load_scenario(cli.run.scenario_file);
    if (cli.run.all_controllers) {
      spec.controllers = study_controllers();
    } else {
      spec.controllers = {cli.run.controller.value_or(s.controller)};
    }
    spec.scenarios.push_back(std::move(s));
  } else {
    spec = default_study(TWIP_SCENARIO_DIR);
  }
  for (Scenario& s : spec.scenarios) apply_overrides(s, cli.study.overrides);
  spec.out_dir = cli.study.out_dir;

  const Clock::time_point t0 = Clock::now();
  std::vector<RunMetrics> runs;
  try {
    runs = run_study(spec, terminal_progress(t0));
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const ScenarioError*>(&e)) throw;
    return bad_input(e.what());
  }
  const double sim_s = seconds_since(t0);
  for (const RunMetrics& m : runs) {
    if (m.window_s > 0.0) continue;
    std::fprintf(stderr,
                 "twip-sim: warning: %s/%s: the run (%.3g s) ended inside the %.3g s start window: no tracking "
                 "error was measured (summary.json: window_s 0, errors null)\n",
                 m.scenario.c_str(), m.controller.c_str(), m.duration_s, spec.start_window_s);
  }
  std::cout << comparison_text(runs);

  ReportContext ctx;
  ctx.command = command;
  ctx.start_window_s = spec.start_window_s;
  ctx.planar_budget_nm = 2.0 * spec.scenarios.front().plant.motor.torque_limit_nm;
  PlotOutcome plots;
  const Clock::time_point t1 = Clock::now();
  if (cli.study.plots) plots = make_plots(spec.out_dir);
  ctx.plots = plots.made;
  ctx.out_dir = spec.out_dir;
  if (cli.study.animate) {
    // One per scenario: its lqr-epe run (the best mode), else its first controller's.
    std::string last;
    for (const RunMetrics& m : runs) {
      if (m.scenario == last) continue;
      last = m.scenario;
      std::string controller = m.controller;
      for (const RunMetrics& n : runs)
        if (n.scenario == m.scenario && n.controller == twip::controller_kind_name(twip::ControllerKind::kLqrEpe)) controller = n.controller;
      const std::string rel = m.scenario + "/" + controller + ".gif";
      const std::filesystem::path dir(spec.out_dir);
      const PlotOutcome a = make_animation((dir / (m.scenario + "/" + controller + ".csv")).string(),
                                           (dir / rel).string(), 10.0);
      if (a.made) {
        ctx.animations.push_back(rel);
      } else {
        std::cout << a.note << "\n";
        break;
      }
    }
  }
  write_report(spec.out_dir, runs, ctx);

  char line[256];
  std::snprintf(line, sizeof line, "\n%zu runs in %.2f s wall", runs.size(), sim_s);
  std::cout << line;
  if (plots.made) {
    std::snprintf(line, sizeof line, ", plots %.2f s", seconds_since(t1));
    std::cout << line;
  }
  std::cout << "; wrote " << spec.out_dir << "/summary.json, " << spec.out_dir << "/report.md and "
            << spec.out_dir << "/<scenario>/<controller>.csv\n";
  if (!plots.note.empty() && cli.study.plots) std::cout << plots.note << "\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const CliArgs cli = parse_cli(std::vector<std::string>(argv + 1, argv + argc));
    switch (cli.command) {
      case CliCommand::kHelp:
        std::cout << usage_text();
        return kExitOk;
      case CliCommand::kDemo:
        run_plant_demo(TWIP_SCENARIO_DIR, std::cout);
        return kExitOk;
      case CliCommand::kAnimate: {
        const AnimateArgs& a = cli.animate;
        const std::string gif = a.out.empty() ? std::filesystem::path(a.log).replace_extension(".gif").string() : a.out;
        if (!std::filesystem::is_regular_file(a.log)) return bad_input(a.log + ": no such run log");
        const PlotOutcome o = make_animation(a.log, gif, a.fps);
        if (!o.made) return bad_input(o.note);
        std::cout << "wrote " << gif << "\n";
        return kExitOk;
      }
      case CliCommand::kRun:
      case CliCommand::kStudy:
        return study_command(cli, command_line(argc, argv));
      case CliCommand::kSweep:
        try {
          run_sweep_command(cli.sweep, command_line(argc, argv), std::cout);
        } catch (const std::runtime_error& e) {
          if (dynamic_cast<const ScenarioError*>(&e)) throw;
          return bad_input(e.what());
        }
        return kExitOk;
      case CliCommand::kFaults:
        return run_faults_command(cli.faults, command_line(argc, argv), std::cout);
    }
  } catch (const UsageError& e) {
    return bad_input(e.what());
  } catch (const ScenarioError& e) {
    return bad_input(e.what());
  } catch (const std::exception& e) {
    std::cerr << "twip-sim: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}
