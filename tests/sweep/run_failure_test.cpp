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
  for (int k = 0; k < 10; ++k) CHECK_FALSE(mon.update(k * 0.01, 0.0, 0.0, 0.0, 1.5, 0.0).ran_away);
  CHECK_FALSE(mon.update(0.1, 0.0, 0.0, 0.0, 0.3, 0.0).ran_away);
  for (int k = 0; k < 10; ++k) CHECK_FALSE(mon.update(0.11 + k * 0.01, 0.0, 0.0, 0.0, 1.5, 0.0).ran_away);
  CHECK(mon.update(0.21, 0.0, 0.0, 0.0, 1.5, 0.0).ran_away);
  CHECK(mon.failure().cause == RunFailure::Cause::kVelocityError);
  // THEN it stays latched once the excess is gone; flat ground is never left
  CHECK(mon.update(0.22, 1e6, 0.0, 0.0, 0.0, 0.0).ran_away);
  CHECK_FALSE(mon.failure().left_ground);
  CHECK(failure_name(mon.failure()) == "ran-away");
}

TEST_CASE("RunFailureMonitor: each limit counts its own ticks; a lost reference is a position-error runaway") {
  RunFailureMonitor::Params p;
  p.hold_s = 0.05;
  p.tick_s = 0.01;
  RunFailureMonitor mon(p, TerrainSpec{});
  // GIVEN 3 m behind the reference at the right speed for 6 ticks
  for (int k = 0; k < 5; ++k) CHECK_FALSE(mon.update(k * 0.01, 0.0, 0.0, 3.0, 0.3, 0.3).ran_away);
  CHECK(mon.update(0.05, 0.0, 0.0, 3.0, 0.3, 0.3).ran_away);
  CHECK(mon.failure().cause == RunFailure::Cause::kPositionError);
  CHECK(std::string(cause_name(mon.failure().cause)) == "position-error");
}

TEST_CASE("RunFailureMonitor: the validated ground is harmonic's checked range and piecewise's corners") {
  RunFailureMonitor::Params p;
  TerrainSpec harmonic;
  harmonic.kind = TerrainKind::kHarmonic;
  RunFailureMonitor h(p, harmonic);
  CHECK_FALSE(h.update(0.0, 99.9, 0, 0, 0, 0).left_ground);
  CHECK(h.update(0.0, -100.1, 0, 0, 0, 0).left_ground);
  TerrainSpec pw;
  pw.kind = TerrainKind::kPiecewise;
  pw.points = {{-1.0, 0.0}, {3.0, 0.5}};
  RunFailureMonitor w(p, pw);
  CHECK_FALSE(w.update(0.0, -1.0, 0, 0, 0, 0).left_ground);
  CHECK_FALSE(w.update(0.0, 3.0, 0, 0, 0, 0).left_ground);
  CHECK(w.update(0.0, 3.001, 0, 0, 0, 0).left_ground);
  CHECK(failure_name(w.failure()) == "left-ground");
}
