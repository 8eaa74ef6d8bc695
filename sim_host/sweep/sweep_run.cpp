#include "sim_host/sweep/sweep_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sim_host/sil/measured_run.hpp"
#include "sim_host/sil/parallel_runs.hpp"

namespace twip::sim {

std::string SweepResult::case_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "case-%04d.toml", index);
  return (std::filesystem::path(out_dir) / "cases" / name).string();
}

namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << text;
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& opt) {
  SweepResult result;
  result.spec = spec;
  result.out_dir = opt.out_dir;
  const std::filesystem::path cases_dir = std::filesystem::path(opt.out_dir) / "cases";
  std::error_code ec;
  std::filesystem::create_directories(cases_dir, ec);
  if (ec) throw std::runtime_error(cases_dir.string() + ": cannot create output directory (" + ec.message() + ")");

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const auto n_cases = static_cast<std::size_t>(spec.cases);
  result.cases.resize(n_cases);
  int done = 0;
  run_parallel(
      n_cases, opt.jobs,
      [&](std::size_t i) {
        const std::string path = result.case_path(static_cast<int>(i));
        result.cases[i] = make_sweep_case(spec, static_cast<int>(i), path);
        write_file(path, result.cases[i].toml);
      },
      [&](std::size_t) {
        if (opt.progress) opt.progress("cases", ++done, spec.cases);
      });

  const Clock::time_point t1 = Clock::now();
  result.cases_wall_s = std::chrono::duration<double>(t1 - t0).count();
  const std::size_t n_ctl = spec.controllers.size();
  result.runs.resize(n_cases * n_ctl);
  done = 0;
  run_parallel(
      result.runs.size(), opt.jobs,
      [&](std::size_t j) {
        SweepRun& run = result.runs[j];
        run.sweep_case = &result.cases[j / n_ctl];
        run.controller = spec.controllers[j % n_ctl];
        Scenario s = run.sweep_case->scenario;
        s.controller = run.controller;
        run.metrics = measured_run(s, kSweepStartWindowS, nullptr);
      },
      [&](std::size_t) {
        if (opt.progress) opt.progress("runs", ++done, static_cast<int>(result.runs.size()));
      });
  result.runs_wall_s = std::chrono::duration<double>(Clock::now() - t1).count();
  return result;
}

}  // namespace twip::sim
