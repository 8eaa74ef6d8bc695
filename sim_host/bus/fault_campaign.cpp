#include "sim_host/bus/fault_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace twip::sim {

namespace {

constexpr FaultKind kKinds[] = {
    FaultKind::kImuLoss,    FaultKind::kImuStuck,   FaultKind::kImuJump,  FaultKind::kEncoderJump,
    FaultKind::kEncoderWrap, FaultKind::kDriverReset, FaultKind::kTorqueLoss, FaultKind::kBusOff,
    FaultKind::kSyncPause,  FaultKind::kDuplicate,  FaultKind::kReorder,  FaultKind::kBabble,
};
constexpr uint64_t kCaseStride = 0x9E3779B97F4A7C15ull;

double uniform(FaultDice& d, double lo, double hi) { return lo + (hi - lo) * d.roll(); }
int pick(FaultDice& d, int n) { return std::min(n - 1, static_cast<int>(d.roll() * n)); }
int signed_count(FaultDice& d, int max) {
  const int n = 1 + pick(d, max);
  return d.roll() < 0.5 ? -n : n;
}

}  // namespace

const char* campaign_outcome_name(CampaignOutcome o) {
  switch (o) {
    case CampaignOutcome::kBalanced: return "balanced";
    case CampaignOutcome::kStopped: return "stopped";
    case CampaignOutcome::kNeither: return "neither";
  }
  return "?";
}

int CampaignResult::count(CampaignOutcome o) const {
  return static_cast<int>(std::count_if(cases.begin(), cases.end(), [o](const CampaignCase& c) { return c.outcome == o; }));
}

FaultSchedule campaign_faults(const CampaignSpec& spec, int index) {
  FaultDice d(spec.seed * kCaseStride + static_cast<uint64_t>(index));
  FaultSchedule out;
  const int n = 1 + pick(d, spec.max_faults);
  std::array<bool, 2> wrapped{};
  for (int i = 0; i < n; ++i) {
    ScheduledFault f;
    f.kind = kKinds[pick(d, static_cast<int>(std::size(kKinds)))];
    f.time_s = std::round(uniform(d, 0.0, spec.window_s) * 1000.0) / 1000.0;
    // Log-uniform from one tick to max_duration_s, in whole ms.
    f.duration_s = std::max(0.001, std::round(0.001 * std::pow(spec.max_duration_s / 0.001, d.roll()) * 1000.0) / 1000.0);
    switch (f.kind) {
      case FaultKind::kImuLoss:
      case FaultKind::kTorqueLoss:
        f.loss = std::round(uniform(d, 0.05, 1.0) * 100.0) / 100.0;
        if (f.kind == FaultKind::kTorqueLoss) f.wheel = pick(d, 3) - 1;
        break;
      case FaultKind::kImuJump:
        f.gyro_radps = std::round(uniform(d, -30.0, 30.0) * 10.0) / 10.0;
        f.accel_mps2 = d.roll() < 0.5 ? 0.0 : std::round(uniform(d, -50.0, 50.0) * 10.0) / 10.0;
        if (f.gyro_radps == 0.0 && f.accel_mps2 == 0.0) f.gyro_radps = 1.0;
        break;
      case FaultKind::kEncoderJump:
        f.wheel = pick(d, 2);
        f.counts = signed_count(d, 5000);
        break;
      case FaultKind::kEncoderWrap:
        f.wheel = pick(d, 2);
        f.counts = signed_count(d, 100000);
        f.time_s = 0.0;
        f.duration_s = 0.0;
        if (wrapped[f.wheel]) continue;
        wrapped[f.wheel] = true;
        break;
      case FaultKind::kDriverReset:
        f.wheel = pick(d, 2);
        break;
      case FaultKind::kBabble:
        f.frames = static_cast<uint32_t>(1 + pick(d, 200));
        f.id = 0x7F0;
        break;
      case FaultKind::kImuStuck:
      case FaultKind::kBusOff:
      case FaultKind::kSyncPause:
      case FaultKind::kDuplicate:
      case FaultKind::kReorder:
        break;
    }
    out.push_back(f);
  }
  return out;
}

CampaignCase run_campaign_case(const Scenario& base, const FaultSchedule& faults, int index) {
  Scenario s = base;
  s.faults = faults;
  const ControllerKind kind = s.controller.value_or(ControllerKind::kLqr);
  CampaignCase c;
  c.index = index;
  c.faults = faults;
  int fault_tick = -1, stopped_tick = -1, enabled_after = 0, k = 0;
  bool stopped_at_end = false;
  try {
    FirmwareInTheLoop fw{s, FirmwareInTheLoop::Params::for_scenario(s, kind)};
    const RunResult r = run_scenario(s, [&](const SensorFrame& f, double t, const PlantState& x, const PlantKinematics& kin) {
      const TickDecision d = fw.step(f, t, x, kin);
      const ControlOutput& out = fw.output();
      if (fault_tick < 0 && out.telemetry.mode == Mode::kFault) {
        fault_tick = k;
        c.fault = out.telemetry.fault;
      }
      if (fault_tick >= 0 && out.actuator.enable) ++enabled_after;
      const auto applied = fw.node().motor_torque_nm();
      stopped_at_end = applied[0] == 0.0f && applied[1] == 0.0f && fw.node().all_idle();
      if (fault_tick >= 0 && stopped_at_end && stopped_tick < 0) stopped_tick = k;
      if (!stopped_at_end) stopped_tick = -1;
      ++k;
      return d;
    }, nullptr);
    const bool away = r.failure.ran_away || r.failure.left_ground;
    if (fault_tick < 0) {
      c.outcome = (!r.fell && !away) ? CampaignOutcome::kBalanced : CampaignOutcome::kNeither;
      if (c.outcome == CampaignOutcome::kNeither) c.note = r.fell ? "fell without a FAULT" : "ran away without a FAULT";
    } else if (enabled_after == 0 && stopped_at_end) {
      c.outcome = CampaignOutcome::kStopped;
      c.stop_ticks = stopped_tick - fault_tick;
    } else {
      c.outcome = CampaignOutcome::kNeither;
      c.note = enabled_after > 0 ? "torque enabled after the FAULT" : "the drivers still applied torque or were armed at the end";
    }
  } catch (const std::exception& e) {
    c.outcome = CampaignOutcome::kNeither;
    c.note = std::string("the run stopped: ") + e.what();
  }
  return c;
}

CampaignResult run_campaign(const Scenario& base, const CampaignSpec& spec) {
  CampaignResult r;
  for (int i = 0; i < spec.runs; ++i) r.cases.push_back(run_campaign_case(base, campaign_faults(spec, i), i));
  return r;
}

std::string fault_schedule_toml(const FaultSchedule& faults) {
  std::string t;
  char line[128];
  const char* wheels[] = {"both", "left", "right"};
  for (const ScheduledFault& f : faults) {
    t += "[[fault]]\n";
    t += std::string("kind = \"") + fault_kind_name(f.kind) + "\"\n";
    if (f.kind != FaultKind::kEncoderWrap) {
      std::snprintf(line, sizeof line, "time = %.3f\nduration = %.3f\n", f.time_s, f.duration_s);
      t += line;
    }
    switch (f.kind) {
      case FaultKind::kImuLoss:
      case FaultKind::kTorqueLoss:
        std::snprintf(line, sizeof line, "loss = %.2f\n", f.loss);
        t += line;
        if (f.kind == FaultKind::kTorqueLoss) t += std::string("wheel = \"") + wheels[f.wheel + 1] + "\"\n";
        break;
      case FaultKind::kImuJump:
        std::snprintf(line, sizeof line, "gyro = %.1f\naccel = %.1f\n", f.gyro_radps, f.accel_mps2);
        t += line;
        break;
      case FaultKind::kEncoderJump:
      case FaultKind::kEncoderWrap:
        t += std::string("wheel = \"") + wheels[f.wheel + 1] + "\"\ncounts = " + std::to_string(f.counts) + "\n";
        break;
      case FaultKind::kDriverReset:
        t += std::string("wheel = \"") + wheels[f.wheel + 1] + "\"\n";
        break;
      case FaultKind::kBabble:
        t += "frames = " + std::to_string(f.frames) + "\nid = " + std::to_string(f.id) + "\n";
        break;
      default:
        break;
    }
  }
  return t;
}

}  // namespace twip::sim
