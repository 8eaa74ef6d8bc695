#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "sim_host/mujoco/sim_plant.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

using namespace twip::sim;

namespace {

struct Errors {
  bool fell;
  bool left_ground;  // the run ended where a wheel left the modelled ground (its end or side)
  double rms_pos_m;
  double end_heading_rad;  // the true heading at the run's end
  double end_t_s;
  double max_wheel_ahead_m;  // max |r theta_w - pos_m|: how far the wheels turned past the path truth
};

// Whether `s` fell or left the ground, its RMS position error after 2 s and where it ended.
Errors errors_of(const Scenario& s) {
  double sum = 0.0;
  int n = 0;
  double heading = 0.0;
  double wheel_ahead = 0.0;
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const RunLogRow& row) {
    heading = row.psi_rad;
    wheel_ahead = std::max(wheel_ahead, std::fabs(s.plant.robot.r * row.theta_w_rad - row.pos_m));
    if (row.t_s < 2.0) return;
    sum += (row.pos_m - row.pos_ref_m) * (row.pos_m - row.pos_ref_m);
    ++n;
  });
  return {r.fell, r.failure.left_ground, std::sqrt(sum / n), heading, r.end_time_s, wheel_ahead};
}

Errors run(DynamicsModel model) {
  Scenario s = load_scenario(TWIP_SCENARIO_DIR "/slope-updown.toml");
  s.controller = twip::ControllerKind::kLqrEpe;
  s.plant.model = model;
  return errors_of(s);
}

}  // namespace

// 15 %: the target for the two plants' errors (README "Cross-check" has the study).
TEST_CASE("GIVEN slope-updown and lqr-epe WHEN the firmware drives the MuJoCo plant THEN it balances and tracks within 15 % of the planar plant") {
  const Errors mj = run(DynamicsModel::kMujoco);
  const Errors pl = run(DynamicsModel::kTerrain);
  CHECK_FALSE(mj.fell);
  CHECK_FALSE(pl.fell);
  CHECK(mj.rms_pos_m == doctest::Approx(pl.rms_pos_m).epsilon(0.15));
  // The position truth: r theta_w on the planar plant; on MuJoCo the axle's travel, which
  // rolling wheels keep within MuJoCo's contact creep of r theta_w (3.9 mm measured).
  CHECK(pl.max_wheel_ahead_m == 0.0);
  CHECK(mj.max_wheel_ahead_m < 0.01);
}

namespace {

struct Drift {
  bool fell = false;
  double max_yaw_rad = 0.0;
  double max_y_m = 0.0;
};

// The firmware (lqr-epe) on the free-body MuJoCo plant on flat ground with a cross slope,
// told to hold 0.3 m/s straight ahead (yaw rate 0) for `seconds`.
Drift cross_slope_run(double cross_slope_rad, double seconds) {
  Scenario s = load_scenario(TWIP_SCENARIO_DIR "/slope-updown.toml");
  s.plant.model = DynamicsModel::kMujoco;
  s.plant.terrain = TerrainSpec{};
  s.plant.mujoco.free_body = true;
  s.plant.mujoco.cross_slope_rad = cross_slope_rad;
  s.controller = twip::ControllerKind::kLqrEpe;
  s.run.duration_s = seconds;
  const std::unique_ptr<SimPlant> plant = make_sim_plant(s.plant, s.initial.x_m, s.initial_state());
  SensorSuite sensors(s.sensors, s.run.seed);
  const TickController ctl = scenario_controller(s);
  Drift d;
  while (plant->time_s() < seconds - 1e-9) {
    const PlantState x = plant->state();
    const PlantKinematics kin = plant->kinematics();
    const TickDecision t = ctl(sensors.update(x, kin, plant->body_motion()), plant->time_s(), x, kin);
    if (t.hold) continue;
    plant->step(t.tau_nm);
    const Pose3d q = *plant->pose3d();
    d.max_yaw_rad = std::max(d.max_yaw_rad, std::fabs(q.yaw_rad));
    d.max_y_m = std::max(d.max_y_m, std::fabs(q.y_m));
    if (std::fabs(plant->state().theta_b) >= kFallTiltRad) {
      d.fell = true;
      break;
    }
  }
  return d;
}

}  // namespace

// Gravity across a leaning body turns it downhill; the yaw-rate loop must see the turn (the
// MuJoCo plant reports the yaw rate to the IMU and each wheel to its encoder) and hold it.
TEST_CASE("GIVEN a 10 deg cross slope on the free-body MuJoCo plant WHEN driving straight ahead THEN the yaw loop holds the heading") {
  const Drift d = cross_slope_run(10.0 * 3.14159265358979323846 / 180.0, 6.0);
  CHECK_FALSE(d.fell);
  CHECK(d.max_yaw_rad < 0.05);  // 0.012 rad measured; blind to yaw it turned round (3.14)
  CHECK(d.max_y_m < 0.05);      // 6 mm measured; 2.5-3.3 m when it turned downhill
}

namespace {

// RMS position error after 2 s of a 3D scenario file, with `kind` at noise seed `seed`.
Errors run_3d(const char* file, twip::ControllerKind kind, uint64_t seed = 1) {
  Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/") + file);
  s.controller = kind;
  s.run.seed = seed;
  return errors_of(s);
}

}  // namespace

// Turning on a ramp the body rolls and its pitch gyro reads dpsi sin(roll) on top of the pitch
// rate; the attitude estimator's roll and Euler pitch rate keep that out of the pitch.
TEST_CASE("GIVEN the 10 deg ramp and a 0.3 rad/s turn (3d/turn-on-slope.toml) WHEN lqr-epe and smc-epe drive THEN they track as on flat ground") {
  for (const auto kind : {twip::ControllerKind::kLqrEpe, twip::ControllerKind::kSmcEpe}) {
    const Errors e = run_3d("turn-on-slope.toml", kind);
    MESSAGE("rms position error after 2 s: " << e.rms_pos_m << " m");
    CHECK_FALSE(e.fell);  // smc-epe fell at 10.2 s with the planar estimator
    // 0.026 / 0.025 m measured (flat-ground turn 0.032); the planar estimator's 0.627 m
    // (lqr-epe, 1.2 m ahead at 12 s) fails it
    CHECK(e.rms_pos_m < 0.06);
  }
}

// Coming down the bump's far side the left wheel is unloaded and spins at its motor torque
// over its own inertia; the wheel disturbance observer read that as a ground torque of up to
// 43 N m and lqr-epe's lean for it braked harder, and smc-epe's slope EKF ran off (README,
// "The bump"). The slip detector holds both while the wheels' yaw rate parts from the gyro's.
TEST_CASE("GIVEN a 3 cm bump under the left wheel (3d/bump.toml) WHEN lqr-epe and smc-epe drive over it THEN they do not fall") {
  for (const auto kind : {twip::ControllerKind::kLqrEpe, twip::ControllerKind::kSmcEpe}) {
    for (const uint64_t seed : {1u, 2u}) {
      const Errors e = run_3d("bump.toml", kind, seed);
      MESSAGE("seed " << seed << ": rms position error after 2 s: " << e.rms_pos_m << " m");
      CHECK_FALSE(e.fell);        // both fell at 4.1-5.0 s without the slip hold
      CHECK_FALSE(e.left_ground);
      CHECK(e.rms_pos_m < 0.06);  // 0.038-0.046 m measured; lqr 0.021 / 0.022 m
    }
  }
}

// Met faster, the bump's climb made lqr-epe lean for a slope and its lean lead took that lean
// away at the crest while the body still leant: the law drove the wheels under it and a wheel
// left the ground (7 of 8 seeds fell at 0.4 m/s, 8 of 8 at 0.45; lqr and smc-epe stood). The
// lead now ignores a slope change that one wheel meets alone (lqr_epe.hpp).
TEST_CASE("GIVEN the 3 cm bump under the left wheel met at 0.4 and 0.45 m/s WHEN lqr-epe drives over it THEN it does "
          "not fall") {
  for (const double speed : {0.4, 0.45}) {
    for (const uint64_t seed : {2u, 4u}) {
      Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/bump.toml"));
      s.controller = twip::ControllerKind::kLqrEpe;
      s.run.seed = seed;
      s.reference.speed_mps = speed;
      const Errors e = errors_of(s);
      MESSAGE(speed << " m/s, seed " << seed << ": rms position error after 2 s: " << e.rms_pos_m << " m");
      CHECK_FALSE(e.fell);
      CHECK_FALSE(e.left_ground);
    }
  }
}

// Faster still, the far side unloads the left wheel and it spins at its motor torque; fed back
// through the velocity term that asked for more torque on the same wheel: lqr-epe's mean wheel
// speed ran from 0.9 to 11 m/s within 0.15 s at the motors' limit (8 of 8 seeds fell at 0.55 m/s,
// lqr 7 of 8 at 0.6, smc-epe 1 of 8 at 0.55-0.6). While the slip detector reports the slip the
// controllers now see the wheel rate of the tick before it (TractionHold).
TEST_CASE("GIVEN the 3 cm bump under the left wheel met at 0.55-0.6 m/s WHEN lqr-epe, lqr and smc-epe drive over it "
          "THEN none falls: the spinning wheel's rate is not fed back") {
  struct Case {
    twip::ControllerKind kind;
    double speed_mps;
    uint64_t seed;  // one that fell before the hold
  };
  for (const Case c : {Case{twip::ControllerKind::kLqrEpe, 0.55, 1u}, Case{twip::ControllerKind::kLqrEpe, 0.55, 3u},
                       Case{twip::ControllerKind::kLqr, 0.6, 1u}, Case{twip::ControllerKind::kSmcEpe, 0.6, 1u}}) {
    Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/bump.toml"));
    s.controller = c.kind;
    s.run.seed = c.seed;
    s.reference.speed_mps = c.speed_mps;
    const Errors e = errors_of(s);
    MESSAGE(std::string(twip::controller_kind_name(c.kind)) << " at " << c.speed_mps << " m/s, seed " << c.seed
                                              << ": rms position error after 2 s: " << e.rms_pos_m << " m");
    CHECK_FALSE(e.fell);
    CHECK_FALSE(e.left_ground);
  }
}

// Past 0.55 m/s the falls were not at the bump: the robot crossed it upright, turned by 0.08-0.14
// rad, and 3-6 s later its axle dropped off the side of the height-field strips (0.45 track
// either side of each wheel's line). The turn was the heading estimator's: the spinning wheel's
// yaw rate, 5-10 rad/s off the gyro's for ~0.15 s, went into the gyro bias it learns from the
// wheels (tau 2 s), and the yaw loop steered that bias as a turn. The bias filter now takes the
// wheels' difference clipped to 0.05 rad/s (heading_estimator.hpp).
TEST_CASE("GIVEN the 3 cm bump under the left wheel met at 0.6-0.7 m/s WHEN lqr-epe and lqr drive over it THEN the "
          "bump turns them by under 0.04 rad and they stay on the ground: a slipping wheel is no gyro bias") {
  struct Case {
    twip::ControllerKind kind;
    double speed_mps;
    uint64_t seed;
  };
  for (const Case c : {Case{twip::ControllerKind::kLqrEpe, 0.6, 1u}, Case{twip::ControllerKind::kLqrEpe, 0.7, 2u},
                       Case{twip::ControllerKind::kLqr, 0.7, 1u}}) {
    Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/bump.toml"));
    s.controller = c.kind;
    s.run.seed = c.seed;
    s.reference.speed_mps = c.speed_mps;
    const Errors e = errors_of(s);
    MESSAGE(std::string(twip::controller_kind_name(c.kind)) << " at " << c.speed_mps << " m/s, seed " << c.seed << ": heading "
                                              << e.end_heading_rad << " rad at " << e.end_t_s << " s");
    CHECK_FALSE(e.fell);
    CHECK_FALSE(e.left_ground);  // each left the side at 7-9 s with the bias taking the slip
    CHECK(e.end_t_s == doctest::Approx(s.run.duration_s).epsilon(1e-3));
    CHECK(std::fabs(e.end_heading_rad) < 0.04);  // 0.08-0.14 rad before
  }
}

// The strips end 0.45 track either side of each wheel's line: beyond, MuJoCo has no ground and
// the robot would drop into nothing, which is the model's edge and not the controller's fall.
TEST_CASE("GIVEN the bump's height-field ground and a 0.5 rad/s turn WHEN lqr-epe drives THEN the run ends as "
          "left-ground where a wheel passes the side of its strip, upright") {
  Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/bump.toml"));
  s.reference.yaw_rate_radps = 0.5;
  s.reference.yaw_rate_from_s = 2.0;
  const Errors e = errors_of(s);
  MESSAGE("ended at " << e.end_t_s << " s, heading " << e.end_heading_rad << " rad");
  CHECK(e.left_ground);
  CHECK_FALSE(e.fell);
  CHECK(e.end_t_s < s.run.duration_s - 1.0);
}

// A wheel spinning in the air turns without carrying the robot: at 0.8 m/s the bump's far side
// lifts the left wheel and the wheels' mean angle runs 0.33 m past the axle's travel (seed 1).
// Measured on the wheel angle, lqr-epe's RMS position error read 0.349 m while the axle tracked
// its reference to 0.045 m (x - pos_ref from the log); the run's truth is the travel.
TEST_CASE("GIVEN the 3 cm bump met at 0.8 m/s WHEN the left wheel spins in the air THEN the position error is "
          "measured on the axle's travel, not on the spun wheel angle") {
  Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR "/3d/bump.toml"));
  s.reference.speed_mps = 0.8;
  const Errors e = errors_of(s);
  MESSAGE("wheels ahead of the travel by up to " << e.max_wheel_ahead_m << " m; RMS position error " << e.rms_pos_m
                                                  << " m");
  CHECK_FALSE(e.fell);
  CHECK(e.max_wheel_ahead_m > 0.2);  // the spin happened (0.326 m)
  CHECK(e.rms_pos_m < 0.08);         // 0.047 m on the travel
}
