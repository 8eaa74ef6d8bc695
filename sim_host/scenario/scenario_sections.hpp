#pragma once
// The readers of the individual tables of a scenario file (used by scenario_loader.cpp).

#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/plant/plant_config.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

// `value` of `key` (read from `f`) inside its physical envelope (physical_envelope.hpp), or
// a ScenarioError at the key's line.
double enveloped(TomlFields& f, std::string_view key, double value);

TerrainSpec read_terrain(TomlFields& terrain);
// `extra_keys` (a comma list) are read by the caller and listed in the unknown-key hint.
void read_robot(TomlFields& robot, PlantRobotParams& params, std::string_view extra_keys = "");
// [plant_robot]: the [robot] keys plus payload_mass (kg) at payload_height (m, payload.hpp).
void read_plant_robot(TomlFields& robot, PlantRobotParams& params);
// [plant.mujoco]: the MuJoCo plant's body (free_body) and 3D ground features.
void read_mujoco(TomlFields& f, MujocoParams& params);
void read_plant(TomlFields& plant, PlantConfig& config);
void read_motor(TomlFields& motor, MotorParams& params);
void read_sensors(TomlFields& sensors, SensorSuite::Params& params);
// The [[fault]] entries of the root table (none when the file has no [[fault]]).
FaultSchedule read_fault_schedule(TomlFields& root);

}  // namespace twip::sim
