#include <doctest/doctest.h>

#include <string>

#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/measured_run.hpp"
#include "sim_host/sil/run_failure_monitor.hpp"
#include "sim_host/sil/scenario_run.hpp"

using namespace twip::sim;

namespace {

Scenario shipped(const char* name) { return load_scenario(std::string(TWIP_SCENARIO_DIR) + "/" + name + ".toml"); }

}  // namespace

TEST_CASE("issue 12: paper-sine with a 0.05 rad/s gyro bias under smc ran away (x = -109 m) before the IMU calibration; "
          "now the standstill calibration takes the bias out at arming") {
  // GIVEN the pitch gyro reads 0.05 rad/s too much
  Scenario s = shipped("paper-sine");
  s.sensors.imu.gyro_bias_radps[1] = 0.05;
  s.controller = twip::ControllerKind::kSmc;
  // WHEN it runs with the firmware in the loop
  const RunMetrics m = measured_run(s, 2.0, nullptr);
  MESSAGE("rms pos " << m.rms_pos_err_m << " m, duration " << m.duration_s << " s");
  // THEN it is an upright run over the whole 30 s on the validated ground
  CHECK_FALSE(m.fell);
  CHECK_FALSE(m.ran_away);
  CHECK_FALSE(m.left_ground);
  CHECK(m.duration_s == doctest::Approx(30.0));
  CHECK(m.rms_pos_err_m < 0.5);
}

TEST_CASE("issue 12 reproduction: paper-piecewise at 1.0 m/s drives past the last corner and is flagged") {
  Scenario s = shipped("paper-piecewise");
  s.reference.speed_mps = 1.0;
  s.controller = twip::ControllerKind::kSmcEpe;
  std::string last_failure;
  double last_x = 0.0;
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    last_failure = std::string(row.failure);
    last_x = row.x_m;
  });
  // THEN the run ends where the wheel passes x = 15 m (the last corner), flagged in the log
  CHECK(r.failure.left_ground);
  CHECK_FALSE(r.fell);
  CHECK(last_failure == "left-ground");
  CHECK(last_x > 15.0);
  CHECK(last_x < 15.01);
  CHECK(r.end_time_s < 48.0);
}

TEST_CASE("issue 12's +-40 % falls: paper-sine with the plant's l_c x0.6 under smc stalled, the firmware's runaway "
          "stop turned the torque off on the slope and it fell at 17.1 s; now the firmware holds it, a stopped run") {
  // GIVEN the plant's body 40 % shorter than the firmware's model
  Scenario s = shipped("paper-sine");
  s.plant.robot.l_c *= 0.6;
  s.controller = twip::ControllerKind::kSmc;
  // WHEN it runs with the firmware in the loop
  std::string first_failure;
  double stopped_at_s = -1.0;
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    if (stopped_at_s < 0.0 && row.failure == "stopped") stopped_at_s = row.t_s;
    if (first_failure.empty() && row.failure != "none") first_failure = std::string(row.failure);
  });
  MESSAGE("stopped at " << stopped_at_s << " s, end x " << r.end_x_m << " m");
  // THEN it balances to the end of the run, flagged as stopped (a failed run, not an upright one), never away
  CHECK_FALSE(r.fell);
  CHECK(r.end_time_s == doctest::Approx(30.0));
  CHECK(r.failure.stopped);
  CHECK_FALSE(r.failure.ran_away);
  CHECK(first_failure == "stopped");
  CHECK(stopped_at_s > 10.0);
  CHECK(stopped_at_s < 17.1);
  // AND the metrics say so
  const RunMetrics m = measured_run(s, 2.0, nullptr);
  CHECK(m.stopped);
  CHECK_FALSE(m.fell);
}

TEST_CASE("the shipped studies at their own speed are judged upright by the failure monitor") {
  for (const char* name : {"paper-sine", "paper-piecewise", "slope-updown"}) {
    Scenario s = shipped(name);
    s.controller = twip::ControllerKind::kLqrEpe;
    const RunMetrics m = measured_run(s, 2.0, nullptr);
    INFO(name);
    CHECK_FALSE(m.ran_away);
    CHECK_FALSE(m.left_ground);
  }
}

TEST_CASE("RunFailureMonitor: an excess must last hold_s without a break, then latches") {
  RunFailureMonitor::Params p;
  p.hold_s = 0.1;
  p.tick_s = 0.01;
  TerrainSpec flat;
  RunFailureMonitor mon(p, flat);
  // GIVEN a velocity error of 1.5 m/s (limit 1) for 10 ticks, a break, then 11 ticks
  for (int k = 0; k < 10; ++k) CHECK_FALSE(mon.update(k * 0.01, 0.0, 0.0, 0.0, 1.5, 0.0, false).ran_away);
  CHECK_FALSE(mon.update(0.1, 0.0, 0.0, 0.0, 0.3, 0.0, false).ran_away);
  for (int k = 0; k < 10; ++k) CHECK_FALSE(mon.update(0.11 + k * 0.01, 0.0, 0.0, 0.0, 1.5, 0.0, false).ran_away);
  CHECK(mon.update(0.21, 0.0, 0.0, 0.0, 1.5, 0.0, false).ran_away);
  CHECK(mon.failure().cause == RunFailure::Cause::kVelocityError);
  // THEN it stays latched once the excess is gone; flat ground is never left
  CHECK(mon.update(0.22, 1e6, 0.0, 0.0, 0.0, 0.0, false).ran_away);
  CHECK_FALSE(mon.failure().left_ground);
  CHECK(failure_name(mon.failure()) == "ran-away");
}

TEST_CASE("RunFailureMonitor: each limit counts its own ticks; a lost reference is a position-error runaway") {
  RunFailureMonitor::Params p;
  p.hold_s = 0.05;
  p.tick_s = 0.01;
  RunFailureMonitor mon(p, TerrainSpec{});
  // GIVEN 3 m behind the reference at the right speed for 6 ticks
  for (int k = 0; k < 5; ++k) CHECK_FALSE(mon.update(k * 0.01, 0.0, 0.0, 3.0, 0.3, 0.3, false).ran_away);
  CHECK(mon.update(0.05, 0.0, 0.0, 3.0, 0.3, 0.3, false).ran_away);
  CHECK(mon.failure().cause == RunFailure::Cause::kPositionError);
  CHECK(std::string(cause_name(mon.failure().cause)) == "position-error");
}

TEST_CASE("RunFailureMonitor: the firmware's tracking hold is a stopped run, from its first tick; a later runaway wins the column") {
  RunFailureMonitor::Params p;
  p.hold_s = 0.05;
  p.tick_s = 0.01;
  RunFailureMonitor mon(p, TerrainSpec{});
  // GIVEN a robot tracking its reference, then the firmware reporting its controlled stop at 0.02 s
  CHECK_FALSE(mon.update(0.00, 0.0, 0.0, 0.0, 0.3, 0.3, false).stopped);
  CHECK(failure_name(mon.failure()) == "none");
  CHECK(mon.update(0.02, 0.0, 0.0, 0.0, 0.0, 0.0, true).stopped);
  // THEN it latches with the time of the first report, and is no runaway
  CHECK(mon.update(0.03, 0.0, 0.0, 0.0, 0.0, 0.0, false).stopped);
  CHECK(mon.failure().stopped_t_s == 0.02);
  CHECK_FALSE(mon.failure().ran_away);
  CHECK(failure_name(mon.failure()) == "stopped");
  // AND a runaway after it (the robot could not even hold still) names the column
  for (int k = 0; k < 6; ++k) mon.update(0.04 + k * 0.01, 0.0, 0.0, 0.0, 3.0, 0.0, false);
  CHECK(mon.failure().ran_away);
  CHECK(failure_name(mon.failure()) == "ran-away");
}

TEST_CASE("RunFailureMonitor: the validated ground is harmonic's checked range and piecewise's corners") {
  RunFailureMonitor::Params p;
  TerrainSpec harmonic;
  harmonic.kind = TerrainKind::kHarmonic;
  RunFailureMonitor h(p, harmonic);
  CHECK_FALSE(h.update(0.0, 99.9, 0, 0, 0, 0, false).left_ground);
  CHECK(h.update(0.0, -100.1, 0, 0, 0, 0, false).left_ground);
  TerrainSpec pw;
  pw.kind = TerrainKind::kPiecewise;
  pw.points = {{-1.0, 0.0}, {3.0, 0.5}};
  RunFailureMonitor w(p, pw);
  CHECK_FALSE(w.update(0.0, -1.0, 0, 0, 0, 0, false).left_ground);
  CHECK_FALSE(w.update(0.0, 3.0, 0, 0, 0, 0, false).left_ground);
  CHECK(w.update(0.0, 3.001, 0, 0, 0, 0, false).left_ground);
  CHECK(failure_name(w.failure()) == "left-ground");
}

TEST_CASE("RunFailureMonitor: a 3D plant's wheel beyond the side of its ground is left-ground, and it latches") {
  // GIVEN flat ground, which has no end along x
  RunFailureMonitor mon(RunFailureMonitor::Params{}, TerrainSpec{});
  CHECK_FALSE(mon.update(0.0, 1e3, 0, 0, 0, 0, false).left_ground);
  // WHEN the plant reports a wheel off the side once
  CHECK(mon.off_ground_side().left_ground);
  // THEN the run has left the ground from then on
  CHECK(mon.update(0.001, 1e3, 0, 0, 0, 0, false).left_ground);
  CHECK(failure_name(mon.failure()) == "left-ground");
}
