#pragma once
// The C++ header a board or PIL image is built with: a robot file's FirmwareConfig (gains
// derived where the file gives none) as the parameter table's values in table order, with
// the table's layout id, so the firmware needs no TOML reader and no CARE solver.
//
//   const twip::sim::RobotFile f = twip::sim::load_robot_file("robots/my-robot.toml");
//   std::string text = twip::sim::robot_header_text(f, "robots/my-robot.toml");
//
// firmware/config/compiled_config.cpp includes the header TWIP_ROBOT_HEADER names (CMake
// cache variable; default firmware/config/generated/wip_bot.hpp, from robots/wip-bot.toml).

#include <string>

#include "sim_host/scenario/robot_file.hpp"

namespace twip::sim {

// `source` is the name the header cites (a path relative to the repository for the checked-in one).
std::string robot_header_text(const RobotFile& file, const std::string& source);

// README.md's parameter table, one row per parameter table field: file key (section and key),
// unit, range, compiled-in default, meaning. The README holds it between the markers
// <!-- parameter-table:begin --> and <!-- parameter-table:end --> (a test fails when stale).
std::string parameter_table_markdown();

}  // namespace twip::sim
