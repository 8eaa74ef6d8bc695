#include "sim_host/cli/study.hpp"

#include <filesystem>
#include <stdexcept>

#include "sim_host/report/run_log.hpp"
#include "sim_host/report/summary_json.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/measured_run.hpp"
#include "sim_host/sil/parallel_runs.hpp"

namespace twip::sim {

void apply_overrides(Scenario& s, const ScenarioOverrides& o) {
  if (o.robot) use_robot_file(s, *o.robot);  // first: the flags below override the file's values
  if (o.seed) s.run.seed = *o.seed;
  if (o.planar_torque_limit_nm) s.plant.motor.torque_limit_nm = 0.5 * *o.planar_torque_limit_nm;
  if (o.duration_s) s.run.duration_s = *o.duration_s;
  if (o.plant_model) s.plant.model = *o.plant_model;
  if (o.oracle_slope) s.oracle_slope = true;
}

std::vector<ControllerChoice> study_controllers() {
  std::vector<ControllerChoice> all;
  for (const ControllerKind kind : all_controller_kinds()) all.push_back(kind);
  return all;
}

StudySpec default_study(const std::string& scenario_dir) {
  StudySpec spec;
  for (const char* name : {"paper-sine", "paper-piecewise", "slope-updown", "turn-sine"})
    spec.scenarios.push_back(load_scenario(scenario_dir + "/" + name + ".toml"));
  spec.controllers = study_controllers();
  return spec;
}

namespace {

RunMetrics run_one(Scenario s, ControllerChoice c, const StudySpec& spec) {
  s.controller = c;
  const std::filesystem::path dir = std::filesystem::path(spec.out_dir) / s.name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create output directory (" + ec.message() + ")");
  RunLog log((dir / (std::string(controller_name(c)) + ".csv")).string());
  return measured_run(s, spec.start_window_s, &log);
}

}  // namespace

std::vector<RunMetrics> run_study(const StudySpec& spec, const StudyProgress& progress) {
  struct Job {
    std::size_t scenario;
    ControllerChoice controller;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i)
    for (ControllerChoice c : spec.controllers) jobs.push_back({i, c});

  std::vector<RunMetrics> results(jobs.size());
  int done = 0;
  run_parallel(
      jobs.size(), spec.threads,
      [&](std::size_t j) { results[j] = run_one(spec.scenarios[jobs[j].scenario], jobs[j].controller, spec); },
      [&](std::size_t j) {
        ++done;
        if (progress) progress(done, static_cast<int>(jobs.size()), results[j]);
      });
  std::error_code ec;
  std::filesystem::create_directories(spec.out_dir, ec);
  write_summary_json((std::filesystem::path(spec.out_dir) / "summary.json").string(), results);
  return results;
}

}  // namespace twip::sim
