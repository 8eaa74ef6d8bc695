#include "sim_host/cli/sweep_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "sim_host/cli/study_report.hpp"
#include "sim_host/sil/parallel_runs.hpp"
#include "sim_host/sweep/sweep_outputs.hpp"
#include "sim_host/sweep/sweep_run.hpp"
#include "sim_host/sweep/sweep_summary.hpp"

namespace twip::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

void run_sweep_command(const SweepArgs& args, const std::string& command, std::ostream& out) {
  SweepSpec spec = load_sweep_spec(args.sweep_file);
  if (args.cases) spec.cases = *args.cases;
  if (args.seed) spec.seed = *args.seed;
  if (args.oracle_slope) spec.oracle_slope = true;

  SweepOptions opt;
  opt.out_dir = args.out_dir;
  opt.jobs = args.jobs;
  const Clock::time_point t0 = Clock::now();
  if (::isatty(STDERR_FILENO)) {
    opt.progress = [t0, last = -1.0](const char* phase, int done, int total) mutable {
      const double t = seconds_since(t0);
      if (done < total && t - last < 0.2) return;
      last = t;
      std::fprintf(stderr, "\rtwip-sim sweep: %s %d/%d, %.1f s   %s", phase, done, total, t,
                   done == total && phase[0] == 'r' ? "\n" : "");
      std::fflush(stderr);
    };
  }
  SweepResult result = run_sweep(spec, opt);
  const double wall_s = seconds_since(t0);
  const std::vector<ControllerSummary> summary = summarise_sweep(result);

  SweepReportContext ctx;
  ctx.command = command;
  ctx.wall_s = wall_s;
  ctx.threads = parallel_threads(args.jobs);
  write_sweep_outputs(result, summary, ctx);  // runs.csv first: the plot script reads it
  PlotOutcome plots;
  if (args.plots) plots = make_plots(args.out_dir, TWIP_SWEEP_PLOTS_SCRIPT);
  ctx.plots = plots.made;
  if (plots.made) write_sweep_outputs(result, summary, ctx);

  char line[256];
  std::snprintf(line, sizeof line, "%-14s %6s %14s %14s %14s %14s %14s %12s\n", "controller", "runs", "fell",
                "ran away", "left ground", "stopped", "failed", "RMS pos p95");
  out << line;
  for (const ControllerSummary& s : summary) {
    char p95[32];
    if (std::isinf(s.rms_pos_m.p95)) std::snprintf(p95, sizeof p95, "failed");
    else std::snprintf(p95, sizeof p95, "%.3f m", s.rms_pos_m.p95);
    std::snprintf(line, sizeof line, "%-14s %6d %14d %14d %14d %14d %14d %12s\n", controller_name(s.controller), s.runs,
                  s.fell, s.ran_away, s.left_ground, s.stopped, s.failed, p95);
    out << line;
  }
  std::snprintf(line, sizeof line, "\n%zu cases x %zu controllers = %zu runs in %.1f s wall on %u threads", result.cases.size(),
                spec.controllers.size(), result.runs.size(), wall_s, ctx.threads);
  out << line << "; wrote " << args.out_dir << "/{sweep.json,runs.csv,report.md} and " << args.out_dir
      << "/cases/\n";
  if (!plots.note.empty() && args.plots) out << plots.note << "\n";
}

}  // namespace twip::sim
