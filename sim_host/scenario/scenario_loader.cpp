#include "sim_host/scenario/scenario_loader.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "firmware/control/reference_generator.hpp"
#include "sim_host/plant/terrain.hpp"
#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_sections.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

namespace {

InitialCondition read_initial(TomlFields& f) {
  InitialCondition ic;
  ic.x_m = enveloped(f, "x", f.number("x", Bound::kFinite));
  ic.theta_b_rad = f.number("theta_b", Bound::kFinite);
  if (std::fabs(ic.theta_b_rad) >= std::numbers::pi / 2) f.fail("theta_b", "must be within (-pi/2, pi/2)");
  ic.dtheta_b_radps = enveloped(f, "dtheta_b", f.optional_number("dtheta_b", Bound::kFinite).value_or(0.0));
  ic.speed_mps = enveloped(f, "speed", f.optional_number("speed", Bound::kFinite).value_or(0.0));
  f.reject_unknown("x, theta_b, dtheta_b, speed");
  return ic;
}

ReferenceSpec read_reference(TomlFields& f) {
  ReferenceSpec ref;
  ref.speed_mps = f.number("speed", Bound::kFinite);
  if (!within(physical_range("reference.speed"), ref.speed_mps))
    f.fail("speed", "|speed| " + std::to_string(std::fabs(ref.speed_mps)) + " m/s is beyond the firmware's limit of " +
                        std::to_string(ReferenceGenerator::Params{}.max_speed_mps) +
                        " m/s (ReferenceGenerator max_speed_mps): the firmware would clamp it");
  ref.position_m = f.optional_number("position", Bound::kFinite);
  if (ref.position_m) enveloped(f, "position", *ref.position_m);
  if (ref.position_m && !(ref.speed_mps > 0.0)) f.fail("speed", "must be positive (the speed limit of the move to 'position')");
  // A drive frame carries at most 3 rad/s (SPEC-drive.md); the same bound here.
  ref.yaw_rate_radps = f.optional_number("yaw_rate", Bound::kFinite).value_or(0.0);
  if (std::fabs(ref.yaw_rate_radps) > 3.0) f.fail("yaw_rate", "must be within [-3, 3] rad/s");
  if (const auto from = f.optional_number("yaw_rate_from", Bound::kNonNegative)) {
    if (ref.yaw_rate_radps == 0.0) f.fail("yaw_rate_from", "needs a nonzero 'yaw_rate'");
    ref.yaw_rate_from_s = *from;
  }
  f.reject_unknown("speed, position, yaw_rate, yaw_rate_from");
  return ref;
}

ControllerChoice read_controller(TomlFields& f, bool& oracle_slope) {
  const std::string kind = f.string("kind");
  const auto choice = controller_from_name(kind);
  if (!choice) f.fail("kind", "unknown controller '" + kind + "' (expected one of " + controller_choice_names() + ")");
  oracle_slope = f.optional_bool("oracle_slope").value_or(false);
  f.reject_unknown("kind, oracle_slope");
  return *choice;
}

RunSpec read_run(TomlFields& f, double tick_s) {
  RunSpec run;
  run.duration_s = f.number("duration", Bound::kPositive);
  if (run.duration_s > 1e6) f.fail("duration", "must be at most 1e6 s");
  if (run.duration_s < tick_s)
    f.fail("duration", "must be at least one control tick (" + std::to_string(tick_s) + " s): a shorter run runs no tick");
  run.seed = static_cast<uint64_t>(f.integer("seed", 0, std::numeric_limits<int64_t>::max()));
  f.reject_unknown("duration, seed");
  return run;
}

// The terrain of a scenario must satisfy eq (12)/(13) and hold the starting point.
void check_terrain(TomlFields& root, TomlFields& terrain, const Scenario& s) {
  const char* key = s.plant.terrain.kind == TerrainKind::kPiecewise  ? "points"
                    : s.plant.terrain.kind == TerrainKind::kHarmonic ? "terms"
                                                                     : "slope";
  const std::string violation = terrain_violation(s.plant.terrain, s.plant.robot.r);
  if (!violation.empty()) terrain.fail(terrain.node(key) ? key : "kind", violation);
  const auto& pts = s.plant.terrain.points;
  if (s.plant.terrain.kind == TerrainKind::kPiecewise &&
      (s.initial.x_m < pts.front().first || s.initial.x_m > pts.back().first)) {
    TomlFields initial(root.file(), "initial", root.table("initial"));
    initial.fail("x", "must lie on the terrain, between its first and last corner");
  }
}

}  // namespace

void use_robot_file(Scenario& s, const RobotFile& file) {
  s.robot_file = file;
  s.plant.robot = file.robot;
  s.firmware_robot = file.robot;
  s.plant.motor.torque_limit_nm = file.config.torque_limit_nm;
  s.sensors.wheel.counts_per_rev = static_cast<int32_t>(std::lround(protocol::wheel_counts_per_rev(file.config.motor[0])));
  s.sensors.imu.mount_along_m = file.config.imu_height_m;
  s.sensors.imu.gravity_mps2 = file.robot.g;
}

Scenario parse_scenario(std::string_view text, const std::string& file) {
  const toml::table doc = parse_toml(text, file);

  Scenario s;
  s.path = file;
  s.name = std::filesystem::path(file).stem().string();
  TomlFields root(file, "", doc);

  TomlFields terrain(file, "terrain", root.table("terrain"));
  s.plant.terrain = read_terrain(terrain);
  TomlFields initial(file, "initial", root.table("initial"));
  s.initial = read_initial(initial);
  TomlFields reference(file, "reference", root.table("reference"));
  s.reference = read_reference(reference);
  TomlFields controller(file, "controller", root.table("controller"));
  s.controller = read_controller(controller, s.oracle_slope);
  TomlFields run(file, "run", root.table("run"));
  s.run = read_run(run, s.plant.tick_s);

  if (const toml::table* t = root.optional_table("robot")) {
    TomlFields robot(file, "robot", *t);
    if (const auto robot_path = robot.optional_string("file")) {
      std::filesystem::path p(*robot_path);
      if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
      RobotFile robot_file;
      try {
        robot_file = load_robot_file(p.lexically_normal().string());
      } catch (const ScenarioError& e) {
        robot.fail("file", e.what());  // the scenario's line, the robot file's own error
      }
      use_robot_file(s, robot_file);
    }
    read_robot(robot, s.plant.robot, "file");
  }
  s.firmware_robot = s.plant.robot;
  if (const toml::table* t = root.optional_table("plant_robot")) {
    TomlFields robot(file, "plant_robot", *t);
    read_plant_robot(robot, s.plant.robot);
  }
  if (const toml::table* t = root.optional_table("plant")) {
    TomlFields plant(file, "plant", *t);
    read_plant(plant, s.plant);
  }
  if (const toml::table* t = root.optional_table("motor")) {
    TomlFields motor(file, "motor", *t);
    read_motor(motor, s.plant.motor);
  }
  s.sensors.imu.sample_period_s = s.plant.tick_s;
  s.sensors.wheel.sample_period_s = s.plant.tick_s;
  if (const toml::table* t = root.optional_table("sensors")) {
    TomlFields sensors(file, "sensors", *t);
    const int32_t file_counts = s.sensors.wheel.counts_per_rev;
    read_sensors(sensors, s.sensors);
    if (!s.robot_file.path.empty() && s.sensors.wheel.counts_per_rev != file_counts &&
        s.robot_file.config.motor[0].gear_ratio != 1.0f)
      sensors.fail("counts_per_rev", "overrides the encoders of a geared robot file (" + s.robot_file.path +
                                         "): set motor.*.encoder_cpr there instead");
  }
  s.sensors.imu.gravity_mps2 = s.plant.robot.g;
  s.commands_given = root.node("command") != nullptr;
  s.commands = read_operator_timeline(root);
  s.faults = read_fault_schedule(root);
  root.reject_unknown("terrain, initial, reference, controller, run, robot, plant_robot, plant, motor, sensors, command, fault");

  check_terrain(root, terrain, s);
  // Per-key checks above cover these; the validators are the last word on combinations.
  if (const char* bad = s.firmware_robot.validate()) root.fail("robot", std::string("invalid robot parameter ") + bad);
  if (const char* bad = s.plant.robot.validate())
    root.fail("plant_robot", std::string("invalid robot parameter ") + bad);
  if (const char* bad = s.sensors.validate()) root.fail("sensors", std::string("invalid sensor parameter ") + bad);
  if (const EnvelopeViolation v = envelope_violation(s); !v.ok()) {
    const std::string table = v.key.substr(0, v.key.find('.'));
    const toml::node* at = doc[table][v.key.substr(table.size() + 1)].node();
    fail_at(file, at ? at : doc.get(table), v.key, v.reason);
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_input_file(path, "scenario"), path);
}

}  // namespace twip::sim
