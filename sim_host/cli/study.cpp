#include "sim_host/cli/study.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "firmware/control/smc.hpp"
#include "firmware/loop/control_loop.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/report/summary_json.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace twip::sim {

void apply_overrides(Scenario& s, const ScenarioOverrides& o) {
  if (o.seed) s.run.seed = *o.seed;
  if (o.planar_torque_limit_nm) s.plant.motor.torque_limit_nm = 0.5 * *o.planar_torque_limit_nm;
  if (o.duration_s) s.run.duration_s = *o.duration_s;
  if (o.plant_model) s.plant.model = *o.plant_model;
}

std::vector<ControllerChoice> study_controllers() {
  return {ControllerChoice::kLqr, ControllerChoice::kSmc, ControllerChoice::kSmcEpe, ControllerChoice::kSmcEpePlus};
}

StudySpec default_study(const std::string& scenario_dir) {
  StudySpec spec;
  for (const char* name : {"paper-sine", "paper-piecewise", "slope-updown"})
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
  MetricsAccumulator::Params mp;
  mp.start_window_s = spec.start_window_s;
  mp.tick_s = s.plant.tick_s;
  mp.planar_budget_nm = 2.0 * s.plant.motor.torque_limit_nm;
  MetricsAccumulator acc(mp);
  // The SMC law of the firmware's defaults, asked only whether it would guard its inversion.
  const bool smc = c == ControllerChoice::kSmc || c == ControllerChoice::kSmcEpe;
  const ControlLoop::Params loop = ControlLoop::Params::for_robot(RobotParams{});
  const Smc law(c == ControllerChoice::kSmc ? loop.controllers.smc : loop.controllers.smc_epe.smc);
  long guarded = 0, window = 0;
  auto sink = [&](const RunLogRow& row) {
    acc.add(row);
    if (!smc || row.t_s + 0.5 * mp.tick_s < mp.start_window_s) return;
    ControllerInput in;
    in.theta_b_rad = static_cast<float>(row.theta_b_rad);
    const float alpha = c == ControllerChoice::kSmc ? 0.0f : static_cast<float>(row.alpha_hat_rad);
    guarded += law.law(in, 0.0f, 0.0f, alpha).status == ControllerStatus::kModelGuarded;
    ++window;
  };
  const RunResult r = run_scenario(s, scenario_controller(s), &log, sink);
  log.close();
  RunMetrics m = acc.finish(s.name, controller_name(c), r.fell);
  if (smc && window > 0) m.model_guard_fraction = static_cast<double>(guarded) / static_cast<double>(window);
  return m;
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
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  int done = 0;
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        results[j] = run_one(spec.scenarios[jobs[j].scenario], jobs[j].controller, spec);
      } catch (...) {
        errors[j] = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, static_cast<int>(jobs.size()), results[j]);
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n_threads =
      std::min<std::size_t>(jobs.size(), spec.threads > 0 ? static_cast<std::size_t>(spec.threads) : cores);
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(worker);
    worker();
  }
  // The first failure in job order, so the message does not depend on thread timing.
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::error_code ec;
  std::filesystem::create_directories(spec.out_dir, ec);
  write_summary_json((std::filesystem::path(spec.out_dir) / "summary.json").string(), results);
  return results;
}

}  // namespace twip::sim
