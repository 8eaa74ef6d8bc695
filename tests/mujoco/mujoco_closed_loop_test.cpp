#include <doctest/doctest.h>

#include <cmath>

#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

using namespace twip::sim;

namespace {

struct Errors {
  bool fell;
  double rms_pos_m;
};

Errors run(DynamicsModel model) {
  Scenario s = load_scenario(TWIP_SCENARIO_DIR "/slope-updown.toml");
  s.controller = twip::ControllerKind::kLqrEpe;
  s.plant.model = model;
  double sum = 0.0;
  int n = 0;
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    if (row.t_s < 2.0) return;
    sum += (row.pos_m - row.pos_ref_m) * (row.pos_m - row.pos_ref_m);
    ++n;
  });
  return {r.fell, std::sqrt(sum / n)};
}

}  // namespace

// 15 %: the target for the two plants' errors (README "Cross-check" has the study).
TEST_CASE("GIVEN slope-updown and lqr-epe WHEN the firmware drives the MuJoCo plant THEN it balances and tracks within 15 % of the planar plant") {
  const Errors mj = run(DynamicsModel::kMujoco);
  const Errors pl = run(DynamicsModel::kTerrain);
  CHECK_FALSE(mj.fell);
  CHECK_FALSE(pl.fell);
  CHECK(mj.rms_pos_m == doctest::Approx(pl.rms_pos_m).epsilon(0.15));
}
