#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "sim_host/scenario/scenario_sections.hpp"

namespace twip::sim {

namespace {

void set_if(TomlFields& f, std::string_view key, Bound bound, double& out) {
  if (const auto v = f.optional_number(key, bound)) out = *v;
}

template <std::size_t N>
void set_vector_if(TomlFields& f, std::string_view key, std::array<double, N>& out) {
  const toml::array* a = f.optional_array(key);
  if (!a) return;
  if (a->size() != N) f.fail(key, "expected an array of " + std::to_string(N) + " numbers");
  for (std::size_t i = 0; i < N; ++i)
    out[i] = number_value(f.file(), *a->get(i), f.key_path(key), Bound::kFinite);
}

}  // namespace

void read_robot(TomlFields& f, PlantRobotParams& p) {
  set_if(f, "m_w", Bound::kPositive, p.m_w);
  set_if(f, "m_b", Bound::kPositive, p.m_b);
  set_if(f, "I_b", Bound::kPositive, p.I_b);
  set_if(f, "I_w", Bound::kNonNegative, p.I_w);
  set_if(f, "r", Bound::kPositive, p.r);
  set_if(f, "l_c", Bound::kPositive, p.l_c);
  set_if(f, "g", Bound::kPositive, p.g);
  set_if(f, "c_w", Bound::kNonNegative, p.c_w);
  f.reject_unknown("m_w, m_b, I_b, I_w, r, l_c, g, c_w");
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
  f.reject_unknown("model, substeps");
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
  if (const auto scale = f.optional_number("noise", Bound::kNonNegative)) {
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
  if (const auto n = f.optional_integer("latency", 0, 1000)) s.imu.latency_ticks = static_cast<int>(*n);
  if (const auto n = f.optional_integer("counts_per_rev", 1, int64_t{1} << 30))
    s.wheel.counts_per_rev = static_cast<int32_t>(*n);
  if (const auto n = f.optional_integer("encoder_offset", std::numeric_limits<int32_t>::min(),
                                        std::numeric_limits<int32_t>::max()))
    s.wheel.initial_count = static_cast<int32_t>(*n);
  f.reject_unknown("noise, gyro_bias, accel_bias, mount, latency, counts_per_rev, encoder_offset");
}

}  // namespace twip::sim
