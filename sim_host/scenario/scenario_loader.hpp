#pragma once
// Scenario files (DESIGN.md section 5) to Scenario values. Strict: a missing key, a wrong
// type, an unknown key, a non-finite or out-of-range number, or a terrain that violates
// eq (12)/(13) throws ScenarioError with one line "FILE:LINE: key 'table.key': reason".
// Nothing is silently defaulted except the optional keys documented in sim_host/scenarios/.

#include <string>
#include <string_view>

#include "sim_host/scenario/scenario.hpp"
#include "sim_host/scenario/scenario_error.hpp"

namespace twip::sim {

Scenario load_scenario(const std::string& path);
// The same from text already in memory; `file` names it in messages and gives the name.
Scenario parse_scenario(std::string_view text, const std::string& file);

// `s` with `file`'s robot for plant and firmware alike, its motor torque limit, encoder
// resolution, IMU height and gravity: what [robot] file = "..." does before the scenario's
// own [robot], [motor] and [sensors] keys, and what twip-sim --robot does after loading.
void use_robot_file(Scenario& s, const RobotFile& file);

}  // namespace twip::sim
