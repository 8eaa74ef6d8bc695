#include "sim_host/sweep/sweep_outputs.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "sim_host/report/summary_json.hpp"

namespace twip::sim {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string num(double v) {
  std::string s;
  append_json_number(s, v);
  return s;
}

std::string fixed(double v, int digits) {
  if (std::isinf(v)) return "failed";
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string short_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string percent(int n, int of) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d (%.1f %%)", n, of > 0 ? 100.0 * n / of : 0.0);
  return buf;
}

const char* failure_of(const SweepRun& r) {
  if (r.metrics.fell) return "fell";
  if (r.metrics.left_ground) return "left ground";
  if (r.metrics.ran_away) return "ran away";
  if (r.metrics.stopped) return "stopped";
  return "upright";
}

std::string outcome_of(const SweepRun& r) {
  std::string o = failure_of(r);
  if (r.metrics.ran_away && !r.metrics.fell) o += std::string(" (") + r.metrics.ran_away_cause + ")";
  return o;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << text;
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

void percentiles_json(std::string& out, const char* key, const Percentiles& p) {
  out += std::string(", \"") + key + "\": {\"p50\": " + num(p.p50) + ", \"p90\": " + num(p.p90) +
         ", \"p95\": " + num(p.p95) + ", \"max\": " + num(p.max) + "}";
}

}  // namespace

std::string sweep_runs_csv(const SweepResult& result) {
  std::string out = "case,ground,controller";
  for (const PerturbationInfo& p : perturbation_table()) out += std::string(",") + p.column;
  out += ",failed,fell,ran_away,left_ground,stopped,ran_away_cause,duration_s,rms_pos_err_m,max_pos_err_m,rms_vel_err_mps,max_vel_err_mps,"
         "max_abs_tilt_rad,rms_torque_nm,torque_tv_nmps,sat_fraction,rms_slope_err_rad,slope_hold_max_s,"
         "slope_settle_max_s\n";
  for (const SweepRun& r : result.runs) {
    const RunMetrics& m = r.metrics;
    out += std::to_string(r.sweep_case->index) + "," + r.sweep_case->ground + "," + controller_name(r.controller);
    for (double v : r.sweep_case->values) {
      out += ',';
      out += num(v);
    }
    for (bool b : {r.failed(), m.fell, m.ran_away, m.left_ground, m.stopped}) out += b ? ",1" : ",0";
    out += ',';
    out += m.ran_away_cause;
    for (double v : {m.duration_s, m.rms_pos_err_m, m.max_pos_err_m, m.rms_vel_err_mps, m.max_vel_err_mps,
                     m.max_abs_tilt_rad, m.rms_torque_nm, m.torque_tv_nmps, m.sat_fraction, m.rms_slope_err_rad,
                     m.slope_hold_max_s}) {
      out += ',';
      out += num(v);
    }
    out += ',';
    if (!std::isnan(m.slope_settle_max_s)) out += num(m.slope_settle_max_s);
    out += '\n';
  }
  return out;
}

std::string sweep_json(const SweepResult& result, const std::vector<ControllerSummary>& summary) {
  const SweepSpec& spec = result.spec;
  std::string out = "{\"sweep\": ";
  append_json_string(out, spec.path);
  out += ", \"cases\": " + std::to_string(spec.cases) + ", \"seed\": " + std::to_string(spec.seed) +
         ", \"duration_s\": " + num(spec.duration_s) + ", \"start_window_s\": " + num(kSweepStartWindowS) +
         ", \"oracle_slope\": " + (spec.oracle_slope ? "true" : "false") +
         ",\n \"ranges\": {";
  bool first = true;
  for (std::size_t p = 0; p < kPerturbationCount; ++p) {
    if (!spec.ranges[p]) continue;
    out += std::string(first ? "" : ", ") + "\"" + perturbation_table()[p].column + "\": [" + num(spec.ranges[p]->lo) +
           ", " + num(spec.ranges[p]->hi) + "]";
    first = false;
  }
  out += "},\n \"controllers\": [";
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const ControllerSummary& s = summary[i];
    const double n = s.runs > 0 ? s.runs : 1;
    out += std::string(i == 0 ? "\n" : ",\n") + "  {\"controller\": \"" + controller_name(s.controller) +
           "\", \"runs\": " + std::to_string(s.runs) + ", \"fell\": " + std::to_string(s.fell) +
           ", \"fall_rate\": " + num(s.fell / n) + ", \"ran_away\": " + std::to_string(s.ran_away) +
           ", \"runaway_rate\": " + num(s.ran_away / n) + ", \"left_ground\": " + std::to_string(s.left_ground) +
           ", \"stopped\": " + std::to_string(s.stopped) +
           ", \"failed\": " + std::to_string(s.failed) + ", \"failure_rate\": " + num(s.failed / n);
    percentiles_json(out, "rms_pos_err_m", s.rms_pos_m);
    percentiles_json(out, "rms_vel_err_mps", s.rms_vel_mps);
    percentiles_json(out, "upright_rms_pos_err_m", s.rms_pos_upright_m);
    percentiles_json(out, "upright_max_abs_tilt_rad", s.max_tilt_upright_rad);
    out += ", \"ran_away_by\": {\"speed\": " + std::to_string(s.away_speed) + ", \"velocity_error\": " +
           std::to_string(s.away_velocity) + ", \"position_error\": " + std::to_string(s.away_position) + "}";
    out += ", \"envelope\": {\"rms_pos_err_m\": " + num(s.envelope.rms_pos_err_m) + ", \"max_pos_err_m\": " +
           num(s.envelope.max_pos_err_m) + ", \"max_vel_err_mps\": " + num(s.envelope.max_vel_err_mps) +
           ", \"max_abs_tilt_rad\": " + num(s.envelope.max_abs_tilt_rad) + "}";
    out += ", \"failure_free_range\": {";
    bool f = true;
    for (std::size_t p = 0; p < kPerturbationCount; ++p) {
      if (!spec.ranges[p]) continue;
      out += std::string(f ? "" : ", ") + "\"" + perturbation_table()[p].column + "\": ";
      out += s.failure_free[p] ? std::string("[") + num(s.failure_free[p]->lo) + ", " + num(s.failure_free[p]->hi) + "]"
                               : std::string("null");
      f = false;
    }
    out += "}, \"worst_cases\": [";
    for (std::size_t k = 0; k < s.worst.size(); ++k)
      out += (k == 0 ? "" : ", ") + std::to_string(result.runs[s.worst[k]].sweep_case->index);
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

std::string rerun_command(const SweepResult& result, const SweepRun& run) {
  return "twip-sim run " + result.case_path(run.sweep_case->index) + " --controller " + controller_name(run.controller) +
         " --out " + (std::filesystem::path(result.out_dir) / "rerun").string();
}

std::string sweep_report_md(const SweepResult& result, const std::vector<ControllerSummary>& summary,
                            const SweepReportContext& ctx) {
  const SweepSpec& spec = result.spec;
  std::string md = "# Robustness sweep\n\n";
  md += "`" + ctx.command + "`: " + std::to_string(spec.cases) + " random grounds (" +
        (spec.harmonic && spec.piecewise ? "harmonic or piecewise" : spec.harmonic ? "harmonic" : "piecewise") +
        ", each accepted by the scenario loader), each run " + fixed(spec.duration_s, 1) + " s by " +
        std::to_string(spec.controllers.size()) + " controllers with the firmware's ControlLoop in the loop: " +
        std::to_string(result.runs.size()) + " runs in " + fixed(ctx.wall_s, 1) + " s wall on " +
        std::to_string(ctx.threads) + " threads (making the cases " + fixed(result.cases_wall_s, 1) + " s, the runs " +
        fixed(result.runs_wall_s, 1) + " s). Sweep seed " + std::to_string(spec.seed) + "." +
        (spec.oracle_slope ? " **Oracle slope**: the controllers were given the true slope under the wheel instead of "
                             "the EKF's estimate (a diagnostic; compare with the same sweep without it)."
                           : "") +
        "\n\n";
  md += "Every case is a scenario file (`cases/case-NNNN.toml`): the firmware is told the nominal robot "
        "(`[robot]`, defaults), the world is the perturbed one (`[plant_robot]`). Errors are RMS after a " +
        fixed(kSweepStartWindowS, 0) +
        " s start window. A run **failed** when it fell (|theta_b| reached 90 deg), ran away (path speed "
        "above 2 m/s, |p - p_ref| above 2 m or |v - v_ref| above 1 m/s for 1 s without a break), left the "
        "checked ground (harmonic: |x| > 100 m; piecewise: beyond its first or last corner) or was **stopped** "
        "by the firmware (its runaway monitor found the robot could not follow on a sound vertical and held it "
        "at rest, upright: the robot's own controlled stop).\n\n";
  md += "## Perturbations drawn (uniform in each range, per case)\n\n| perturbation | range | unit | nominal |\n|---|---|---|---|\n";
  for (std::size_t p = 0; p < kPerturbationCount; ++p) {
    if (!spec.ranges[p]) continue;
    const PerturbationInfo& pi = perturbation_table()[p];
    md += std::string("| ") + pi.column + " | " + short_num(spec.ranges[p]->lo) + " .. " + short_num(spec.ranges[p]->hi) +
          " | " + pi.unit + " | " + short_num(pi.nominal) + " |\n";
  }
  md += "\nRobot factors (m_b, l_c, I_b, c_w, r) multiply the nominal robot's value, for the plant only; the payload "
        "is a point mass on the body axis at payload_height above the axle, folded into the plant's m_b, l_c and "
        "I_b. Biases are drawn per axis (x, y, z).\n\n";
  md += "## Result per controller\n\nPercentiles over all runs rank a failed run worst (\"failed\" where a "
        "percentile lands on one); \"upright\" columns use the runs that did not fail.\n\n";
  md += "| controller | runs | fell | ran away | left ground | stopped | failed | RMS pos p50 (m) | RMS pos p95 (m) | "
        "RMS vel p95 (m/s) | upright RMS pos p95 (m) | upright max tilt p95 (deg) |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ControllerSummary& s : summary)
    md += std::string("| ") + controller_name(s.controller) + " | " + std::to_string(s.runs) + " | " +
          percent(s.fell, s.runs) + " | " + percent(s.ran_away, s.runs) + " | " + percent(s.left_ground, s.runs) +
          " | " + percent(s.stopped, s.runs) + " | " + percent(s.failed, s.runs) + " | " + fixed(s.rms_pos_m.p50, 3) + " | " + fixed(s.rms_pos_m.p95, 3) +
          " | " + fixed(s.rms_vel_mps.p95, 3) + " | " + fixed(s.rms_pos_upright_m.p95, 3) + " | " +
          fixed(s.max_tilt_upright_rad.p95 * kDeg, 1) + " |\n";
  md += "\nA run away by limit (the first to hold for 1 s): ";
  for (const ControllerSummary& s : summary)
    md += std::string("`") + controller_name(s.controller) + "` speed " + std::to_string(s.away_speed) + ", velocity error " +
          std::to_string(s.away_velocity) + ", position error " + std::to_string(s.away_position) + "; ";
  md += "a position-error runaway is a lost reference: the robot stays upright and keeps a speed near the "
        "reference's, but more than 2 m from where it should be.\n";
  md += "\n## Envelope (the worst of the upright runs)\n\n| controller | RMS pos (m) | max pos err (m) | "
        "max vel err (m/s) | max tilt (deg) |\n|---|---:|---:|---:|---:|\n";
  for (const ControllerSummary& s : summary)
    md += std::string("| ") + controller_name(s.controller) + " | " + fixed(s.envelope.rms_pos_err_m, 3) + " | " +
          fixed(s.envelope.max_pos_err_m, 3) + " | " + fixed(s.envelope.max_vel_err_mps, 3) + " | " +
          fixed(s.envelope.max_abs_tilt_rad * kDeg, 1) + " |\n";
  md += "\n## Failure-free ranges\n\nPer perturbation, the drawn values around the nominal one with no failed run "
        "of the controller in between (bounded by the nearest failures; the whole drawn range when none failed). "
        "The other perturbations vary meanwhile, so a narrow range means failures happen near nominal for "
        "other reasons too; the failure-rate plot shows the trend.\n\n| perturbation |";
  for (const ControllerSummary& s : summary) md += std::string(" ") + controller_name(s.controller) + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < summary.size(); ++i) md += "---|";
  md += "\n";
  for (std::size_t p = 0; p < kPerturbationCount; ++p) {
    if (!spec.ranges[p]) continue;
    md += std::string("| ") + perturbation_table()[p].column + " |";
    for (const ControllerSummary& s : summary)
      md += s.failure_free[p] ? std::string(" ") + short_num(s.failure_free[p]->lo) + " .. " + short_num(s.failure_free[p]->hi) + " |"
                              : std::string(" none |");
    md += "\n";
  }
  md += "\n## Worst cases\n\nFailures first (earliest end first), then the largest RMS position error. Each line "
        "re-runs as one scenario with the command beside it (same numbers, plus the run log and plots).\n\n";
  for (const ControllerSummary& s : summary) {
    md += std::string("### ") + controller_name(s.controller) + "\n\n| case | ground | outcome | t (s) | RMS pos (m) | "
          "max tilt (deg) | re-run |\n|---:|---|---|---:|---:|---:|---|\n";
    for (std::size_t j : s.worst) {
      const SweepRun& r = result.runs[j];
      md += "| " + std::to_string(r.sweep_case->index) + " | " + r.sweep_case->ground + " | " + outcome_of(r) + " | " +
            fixed(r.metrics.duration_s, 2) + " | " + fixed(r.metrics.rms_pos_err_m, 3) + " | " +
            fixed(r.metrics.max_abs_tilt_rad * kDeg, 1) + " | `" + rerun_command(result, r) + "` |\n";
    }
    md += "\n";
  }
  if (ctx.plots) {
    md += "## Plots\n\n![failure rate against each perturbation](failure_rate.png)\n\n"
          "![CDF of the RMS position error](rms_pos_cdf.png)\n\n![worst cases](worst_cases.png)\n";
  } else {
    md += "No plots: they need /usr/bin/python3 with matplotlib (`apt-get install python3-matplotlib`), "
          "then `/usr/bin/python3 sim_host/report/sweep_plots.py OUT`.\n";
  }
  return md;
}

void write_sweep_outputs(const SweepResult& result, const std::vector<ControllerSummary>& summary,
                         const SweepReportContext& ctx) {
  const std::filesystem::path dir(result.out_dir);
  write_file((dir / "runs.csv").string(), sweep_runs_csv(result));
  write_file((dir / "sweep.json").string(), sweep_json(result, summary));
  write_file((dir / "report.md").string(), sweep_report_md(result, summary, ctx));
}

}  // namespace twip::sim
