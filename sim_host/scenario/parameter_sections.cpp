#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "sim_host/scenario/payload.hpp"
#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_sections.hpp"

namespace twip::sim {

namespace {

void set_if(TomlFields& f, std::string_view key, Bound bound, double& out) {
  if (const auto v = f.optional_number(key, bound)) out = enveloped(f, key, *v);
}

// An integer count whose range is the envelope's.
std::optional<int64_t> optional_count(TomlFields& f, std::string_view key) {
  const auto n = f.optional_integer(key, std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::max());
  if (n) enveloped(f, key, static_cast<double>(*n));
  return n;
}

template <std::size_t N>
void set_vector_if(TomlFields& f, std::string_view key, std::array<double, N>& out) {
  const toml::array* a = f.optional_array(key);
  if (!a) return;
  if (a->size() != N) f.fail(key, "expected an array of " + std::to_string(N) + " numbers");
  for (std::size_t i = 0; i < N; ++i)
    out[i] = enveloped(f, key, number_value(f.file(), *a->get(i), f.key_path(key), Bound::kFinite));
}

}  // namespace

double enveloped(TomlFields& f, std::string_view key, double value) {
  std::string path = f.key_path(key);
  // [plant_robot] is a robot too: the same physical envelope as [robot].
  if (path.starts_with("plant_robot.")) path = "robot." + path.substr(std::string_view("plant_robot.").size());
  const PhysicalRange& range = physical_range(path);
  if (!within(range, value)) f.fail(key, range_message(range));
  return value;
}

namespace {

void read_robot_fields(TomlFields& f, PlantRobotParams& p) {
  set_if(f, "m_w", Bound::kPositive, p.m_w);
  set_if(f, "m_b", Bound::kPositive, p.m_b);
  set_if(f, "I_b", Bound::kPositive, p.I_b);
  set_if(f, "I_w", Bound::kNonNegative, p.I_w);
  set_if(f, "r", Bound::kPositive, p.r);
  set_if(f, "l_c", Bound::kPositive, p.l_c);
  set_if(f, "g", Bound::kPositive, p.g);
  set_if(f, "c_w", Bound::kNonNegative, p.c_w);
  set_if(f, "track", Bound::kPositive, p.track_m);
  set_if(f, "I_bz", Bound::kPositive, p.I_bz);
}

}  // namespace

void read_robot(TomlFields& f, PlantRobotParams& p, std::string_view extra_keys) {
  read_robot_fields(f, p);
  f.reject_unknown(std::string(extra_keys) + (extra_keys.empty() ? "" : ", ") + "m_w, m_b, I_b, I_w, r, l_c, g, c_w, track, I_bz");
}

void read_plant_robot(TomlFields& f, PlantRobotParams& p) {
  read_robot_fields(f, p);
  const double mass = f.optional_number("payload_mass", Bound::kNonNegative).value_or(0.0);
  const auto height = f.optional_number("payload_height", Bound::kFinite);
  if (mass > 0.0 && !height) f.fail("payload_mass", "needs payload_height (m above the axle)");
  f.reject_unknown("m_w, m_b, I_b, I_w, r, l_c, g, c_w, track, I_bz, payload_mass, payload_height");
  p = with_payload(p, mass, height.value_or(0.0));
}

void read_plant(TomlFields& f, PlantConfig& c) {
  if (const auto model = f.optional_string("model")) {
    if (*model == "terrain") {
      c.model = DynamicsModel::kTerrain;
    } else if (*model == "paper") {
      c.model = DynamicsModel::kPaper;
    } else if (*model == "mujoco") {
      c.model = DynamicsModel::kMujoco;
    } else {
      f.fail("model", "must be \"terrain\", \"paper\" or \"mujoco\", got \"" + *model + "\"");
    }
  }
  if (const auto n = f.optional_integer("substeps", 1, 1000)) c.substeps = static_cast<int>(*n);
  if (const toml::table* t = f.optional_table("mujoco")) {
    TomlFields m(f.file(), "plant.mujoco", *t);
    read_mujoco(m, c.mujoco);
  }
  f.reject_unknown("model, substeps, mujoco");
}

void read_mujoco(TomlFields& f, MujocoParams& p) {
  // The MuJoCo plant's 3D body and ground features (mujoco_params.hpp); read in any scenario
  // (twip-sim --plant mujoco may choose the model later), used by the MuJoCo plant only.
  if (const auto free = f.optional_bool("free_body")) p.free_body = *free;
  struct Key {
    const char* key;
    double MujocoParams::*field;
    const char* param;  // MujocoParams::validate()'s name for it
  };
  static constexpr Key kKeys[] = {
      {"cross_slope", &MujocoParams::cross_slope_rad, "cross_slope_rad"},
      {"bump_height", &MujocoParams::bump_height_m, "bump_height_m"},
      {"bump_length", &MujocoParams::bump_length_m, "bump_length_m"},
      {"bump_x", &MujocoParams::bump_x_m, "bump_x_m"},
      {"friction", &MujocoParams::friction, "friction"},
      {"timestep", &MujocoParams::timestep_s, "timestep_s"},
      {"grid_dx", &MujocoParams::grid_dx_m, "grid_dx_m"},
  };
  for (const Key& k : kKeys)
    if (const auto v = f.optional_number(k.key, Bound::kFinite)) p.*(k.field) = *v;
  if (const char* bad = p.validate()) {
    for (const Key& k : kKeys)
      if (std::string_view(bad) == k.param) f.fail(k.key, "outside the MuJoCo plant's range (mujoco_params.hpp " + std::string(bad) + ")");
    f.fail("timestep", std::string("the MuJoCo parameters are refused at ") + bad);
  }
  f.reject_unknown("free_body, cross_slope, bump_height, bump_length, bump_x, friction, timestep, grid_dx");
}

void read_motor(TomlFields& f, MotorParams& m) {
  set_if(f, "torque_limit", Bound::kPositive, m.torque_limit_nm);
  set_if(f, "lag", Bound::kNonNegative, m.lag_tau_s);
  set_if(f, "coulomb", Bound::kNonNegative, m.coulomb_nm);
  set_if(f, "coulomb_width", Bound::kPositive, m.coulomb_width_radps);
  f.reject_unknown("torque_limit, lag, coulomb, coulomb_width");
}

void read_sensors(TomlFields& f, SensorSuite::Params& s) {
  // `noise` scales every noise source at once: 1 = the BMI088-like defaults, 0 = none.
  if (auto scale = f.optional_number("noise", Bound::kNonNegative)) {
    enveloped(f, "noise", *scale);
    s.imu.gyro_noise_density *= *scale;
    s.imu.accel_noise_density *= *scale;
    s.wheel.velocity_noise_radps *= *scale;
  }
  set_vector_if(f, "gyro_bias", s.imu.gyro_bias_radps);
  set_vector_if(f, "accel_bias", s.imu.accel_bias_mps2);
  std::array<double, 2> mount{s.imu.mount_along_m, s.imu.mount_forward_m};
  set_vector_if(f, "mount", mount);
  s.imu.mount_along_m = mount[0];
  s.imu.mount_forward_m = mount[1];
  set_if(f, "misalignment", Bound::kFinite, s.imu.misalignment_rad);
  if (const auto n = optional_count(f, "latency")) s.imu.latency_ticks = static_cast<int>(*n);
  if (const auto n = optional_count(f, "counts_per_rev"))
    s.wheel.counts_per_rev = static_cast<int32_t>(*n);
  if (const auto n = f.optional_integer("encoder_offset", std::numeric_limits<int32_t>::min(),
                                        std::numeric_limits<int32_t>::max()))
    s.wheel.initial_count = static_cast<int32_t>(*n);
  f.reject_unknown("noise, gyro_bias, accel_bias, mount, misalignment, latency, counts_per_rev, encoder_offset");
}

}  // namespace twip::sim
