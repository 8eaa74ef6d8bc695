#include "sim_host/cli/fault_campaign_command.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim_host/bus/fault_campaign.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace twip::sim {

namespace {
constexpr int kExitNeither = 3;

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

int run_faults_command(const FaultsArgs& a, const std::string& command, std::ostream& out) {
  Scenario base = load_scenario(a.scenario_file);
  if (!base.faults.empty()) throw ScenarioError(a.scenario_file + ": key 'fault': the campaign draws the faults; the file must have none");
  if (a.duration_s) base.run.duration_s = *a.duration_s;
  CampaignSpec spec;
  spec.runs = a.runs;
  spec.seed = a.seed;
  spec.window_s = std::max(0.0, base.run.duration_s - 1.5);  // room to see the reaction

  const auto t0 = std::chrono::steady_clock::now();
  const CampaignResult r = run_campaign(base, spec);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::map<int, int> by_code;
  std::array<int, 12> kind_runs{}, kind_stopped{};
  int max_stop = 0, max_stop_bus_ok = 0;  // the latter: runs without a bus-off

  for (const CampaignCase& c : r.cases) {
    if (c.outcome == CampaignOutcome::kStopped) {
      ++by_code[static_cast<int>(c.fault)];
      max_stop = std::max(max_stop, c.stop_ticks);
      const bool bus_off = std::any_of(c.faults.begin(), c.faults.end(),
                                       [](const ScheduledFault& f) { return f.kind == FaultKind::kBusOff; });
      if (!bus_off) max_stop_bus_ok = std::max(max_stop_bus_ok, c.stop_ticks);
    }
    std::array<bool, 12> seen{};
    for (const ScheduledFault& f : c.faults) seen[static_cast<size_t>(f.kind)] = true;
    for (size_t k = 0; k < seen.size(); ++k) {
      kind_runs[k] += seen[k];
      kind_stopped[k] += seen[k] && c.outcome == CampaignOutcome::kStopped;
    }
  }
  char line[256];
  std::snprintf(line, sizeof line, "fault campaign: %d runs of %s (%.3g s each, seed %llu) in %.1f s wall\n", spec.runs,
                base.name.c_str(), base.run.duration_s, static_cast<unsigned long long>(spec.seed), wall_s);
  out << line;
  std::snprintf(line, sizeof line, "  kept balancing %d, FAULT with zero torque and idle drivers %d, neither %d (target 0)\n",
                r.count(CampaignOutcome::kBalanced), r.count(CampaignOutcome::kStopped), r.count(CampaignOutcome::kNeither));
  out << line;
  out << "  FAULT codes:";
  for (const auto& [code, n] : by_code) out << " " << code << ": " << n;
  std::snprintf(line, sizeof line, "; longest FAULT-to-stopped-drivers %d ticks (%d in runs without a bus-off)\n",
                max_stop, max_stop_bus_ok);
  out << line;
  out << "  runs with each kind (stopped of them):";
  for (size_t k = 0; k < kind_runs.size(); ++k)
    out << " " << fault_kind_name(static_cast<FaultKind>(k)) << " " << kind_runs[k] << " (" << kind_stopped[k] << ")";
  out << "\n";

  const int neither = r.count(CampaignOutcome::kNeither);
  if (neither == 0) return 0;
  const std::filesystem::path dir = std::filesystem::path(a.out_dir) / "cases";
  std::filesystem::create_directories(dir);
  const std::string text = file_text(a.scenario_file);
  for (const CampaignCase& c : r.cases) {
    if (c.outcome != CampaignOutcome::kNeither) continue;
    std::snprintf(line, sizeof line, "case-%04d.toml", c.index);
    const std::filesystem::path file = dir / line;
    std::ofstream(file) << text << "\n# " << command << ", run " << c.index << "\n" << fault_schedule_toml(c.faults);
    out << "  neither: " << file.string() << ": " << c.note << " (twip-sim run " << file.string()
        << (a.duration_s ? " --duration " + std::to_string(*a.duration_s) : std::string()) << " --no-plots)\n";
  }
  return kExitNeither;
}

}  // namespace twip::sim
