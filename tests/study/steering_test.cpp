// Steering in closed loop: the firmware's heading estimator, yaw-rate controller and
// allocator against the plant's yaw row, through the same sensor models and drivers as
// every other SIL run. Physics only: no timing is asserted (the step figures are in the
// README, from sim_host/report/yaw_step.py).

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

using namespace twip::sim;

namespace {

const char* kYawStep = R"([terrain]
kind = "flat"
[initial]
x = 0
theta_b = 0.0
[reference]
speed = 0.3
yaw_rate = 0.5
yaw_rate_from = 2.0
[controller]
kind = "smc-epe"
[run]
duration = 6.0
seed = 3
)";

}  // namespace

TEST_CASE("a yaw-rate step while driving: the robot turns at the commanded rate and keeps its balance") {
  // GIVEN 0.3 m/s on level ground and a 0.5 rad/s yaw-rate target from t = 2 s
  const Scenario s = parse_scenario(kYawStep, "yaw-step.toml");
  double psi_at_3 = 0.0, max_abs_dpsi_before = 0.0, max_tilt = 0.0, worst_late_err = 0.0;
  double max_diff_torque_before = 0.0;
  RunLogRow last{};
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    if (row.t_s < 2.0) {
      max_abs_dpsi_before = std::fmax(max_abs_dpsi_before, std::fabs(row.dpsi_radps));
      max_diff_torque_before = std::fmax(max_diff_torque_before, std::fabs(row.tau_right_nm - row.tau_left_nm));
    }
    if (row.t_s >= 3.0 && psi_at_3 == 0.0) psi_at_3 = row.psi_rad;
    if (row.t_s >= 3.0) worst_late_err = std::fmax(worst_late_err, std::fabs(row.dpsi_radps - 0.5));
    max_tilt = std::fmax(max_tilt, std::fabs(row.theta_b_rad));
    last = row;
  });
  // THEN it does not fall, and before the step it holds its heading (only sensor noise
  // asks for a torque difference)
  CHECK_FALSE(r.fell);
  CHECK(max_abs_dpsi_before < 0.02);
  CHECK(max_diff_torque_before < 1.0);
  // AND one second after the step the true yaw rate stays within 0.02 rad/s of 0.5
  CHECK(worst_late_err < 0.02);
  CHECK(last.dpsi_ref_radps == doctest::Approx(0.5));
  // AND the heading grows at that rate, and the path is a circle of radius v / dpsi = 0.6 m:
  // over the 3 s after t = 3 s the heading advances 1.5 rad
  CHECK(last.psi_rad - psi_at_3 == doctest::Approx(1.5).epsilon(0.02));
  // AND the sagittal tracking is undisturbed by the turn
  CHECK(last.vel_mps == doctest::Approx(0.3).epsilon(0.05));
  CHECK(max_tilt < 0.2);
}

TEST_CASE("turning a full circle brings the plane track back to where it started") {
  // GIVEN a constant 0.5 rad/s turn at 0.3 m/s from the release (radius 0.6 m)
  Scenario s = parse_scenario(kYawStep, "circle.toml");
  s.reference.yaw_rate_from_s = 0.0;
  s.run.duration_s = 20.0;
  RunLogRow at_start{}, at_turn{};
  bool started = false, turned = false;
  run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    // Once the speed and the yaw rate have settled (1 s), one full turn later
    if (!started && row.t_s >= 1.0) {
      at_start = row;
      started = true;
    }
    if (started && !turned && row.psi_rad - at_start.psi_rad >= 2.0 * std::numbers::pi) {
      at_turn = row;
      turned = true;
    }
  });
  REQUIRE(turned);
  // THEN one turn takes 2 pi / 0.5 = 12.6 s and the track closes to within 5 cm
  CHECK(at_turn.t_s - at_start.t_s == doctest::Approx(2.0 * std::numbers::pi / 0.5).epsilon(0.02));
  CHECK(std::hypot(at_turn.plane_x_m - at_start.plane_x_m, at_turn.plane_y_m - at_start.plane_y_m) < 0.05);
}
