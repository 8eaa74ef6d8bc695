#pragma once
// A robot file (robots/*.toml): a FirmwareConfig written down, one TOML key per row of the
// parameter table (firmware/config/param_table.hpp): `robot.m_b` is key m_b of [robot],
// `motor.left.node_id` key node_id of [motor.left]. Read strictly, like a scenario: every
// key must be a table field, of its type and within its range, and every failure is one
// ScenarioError line "FILE:LINE: key 'KEY': REASON".
//
//   const twip::sim::RobotFile f = twip::sim::load_robot_file("robots/wip-bot.toml");
//   f.config  // validated: config::validate(f.config) == nullptr
//
// Required: every key of [robot], [motor.left] and [motor.right] (a robot's masses and its
// drivers' wiring have no safe default). Optional, with the defaults README.md's parameter
// table lists: [motor] limits, [telemetry], [imu], [supervisor], [controller] and [gains].
// Gains a file does not give are derived for its robot: the LQR set by CARE (lqr_design's
// balance_gain_for, the compiled-in set's Q and R), the sliding surface by surface_for_robot.

#include <string>
#include <string_view>

#include "firmware/config/firmware_config.hpp"
#include "sim_host/plant/plant_config.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

struct RobotFile {
  std::string path;                // as given; "" for the compiled-in defaults
  config::FirmwareConfig config{};
  PlantRobotParams robot{};        // [robot] as written (double): the plant's robot, exactly
  bool lqr_given = false;          // [gains] lqr_k1..lqr_k4 came from the file (else CARE)
  bool surface_given = false;      // [gains] c1..c3 came from the file (else designed)
};

RobotFile load_robot_file(const std::string& path);
RobotFile parse_robot_file(std::string_view text, const std::string& file);

// Reads the fields of table `section` ("robot", "motor.left", ...) present in `f` into `c`;
// `required` makes every one of them mandatory. Rejects unknown keys (`extra_keys` are read
// elsewhere and allowed, a comma list). Returns how many it read.
int read_config_section(TomlFields& f, std::string_view section, config::FirmwareConfig& c, bool required,
                        std::string_view extra_keys = "");

// `c` with the gains not given derived for its robot; ScenarioError (naming `file`) when no
// LQR design exists for it.
config::FirmwareConfig with_derived_gains(config::FirmwareConfig c, bool lqr_given, bool surface_given,
                                          const std::string& file);

// Why the firmware refuses `c` ("" when it runs): the field and the limit crossed, e.g.
// "gains.c2 = 1: must exceed (m11 + m12) / (m22 + m12) = 1.57 of this robot ...".
std::string config_rejection(const config::FirmwareConfig& c);

}  // namespace twip::sim
