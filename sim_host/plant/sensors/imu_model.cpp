#include "sim_host/plant/sensors/imu_model.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/sensor_scaling.hpp"

namespace twip::sim {

const char* ImuModel::Params::validate() const {
  if (!(gyro_noise_density >= 0.0) || !std::isfinite(gyro_noise_density)) return "gyro_noise_density";
  if (!(accel_noise_density >= 0.0) || !std::isfinite(accel_noise_density)) return "accel_noise_density";
  for (double b : gyro_bias_radps)
    if (!std::isfinite(b)) return "gyro_bias_radps";
  for (double b : accel_bias_mps2)
    if (!std::isfinite(b)) return "accel_bias_mps2";
  if (!std::isfinite(mount_along_m)) return "mount_along_m";
  if (!std::isfinite(mount_forward_m)) return "mount_forward_m";
  if (!(std::fabs(misalignment_rad) < 0.5)) return "misalignment_rad";
  if (latency_ticks < 0 || latency_ticks > 1000) return "latency_ticks";
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) return "sample_period_s";
  if (!(gravity_mps2 > 0.0) || !std::isfinite(gravity_mps2)) return "gravity_mps2";
  return nullptr;
}

float quantise_to_lsb(double value, float lsb) {
  // Clamp first, so the truncating cast below is always in range (and NaN reads zero).
  const double counts = std::clamp(value / static_cast<double>(lsb), -32768.0, 32767.0);
  const auto raw = static_cast<int16_t>(counts < 0.0 ? counts - 0.5 : counts + 0.5);  // nearest
  return static_cast<float>(raw) * lsb;
}

ImuModel::ImuModel(const Params& params, uint64_t seed)
    : params_(params), delay_line_(static_cast<std::size_t>(std::max(params.latency_ticks, 0)) + 1) {
  reset(seed);
}

void ImuModel::reset(uint64_t seed) {
  noise_.reset(seed);
  head_ = 0;
  primed_ = false;
}

std::array<double, 3> ImuModel::true_specific_force(const PlantState& s,
                                                    const PlantKinematics& k) const {
  // World (x, z) unit vectors of the body axes: up the body e_b, body-forward e_f.
  const double sb = std::sin(s.theta_b);
  const double cb = std::cos(s.theta_b);
  const double eb_x = sb, eb_z = cb;
  const double ef_x = cb, ef_z = -sb;
  const double a = params_.mount_along_m;
  const double f = params_.mount_forward_m;
  // r_p = a e_b + f e_f; d(e_b)/dth = e_f, d(e_f)/dth = -e_b, so the point accelerates by
  // a_axle + ddth (a e_f - f e_b) - dth^2 r_p.
  const double w2 = s.dtheta_b * s.dtheta_b;
  const double ddth = k.ddtheta_b_radps2;
  const double ax = k.axle_accel_x_mps2 + ddth * (a * ef_x - f * eb_x) - w2 * (a * eb_x + f * ef_x);
  const double az = k.axle_accel_z_mps2 + ddth * (a * ef_z - f * eb_z) - w2 * (a * eb_z + f * ef_z);
  // Specific force = a - g_vec with g_vec = (0, -g), projected on the body axes.
  const double fx = ax;
  const double fz = az + params_.gravity_mps2;
  return {fx * ef_x + fz * ef_z, k.axle_lateral_accel_mps2, fx * eb_x + fz * eb_z};
}

std::array<double, 3> ImuModel::true_specific_force(const BodyMotion& b) const {
  // Rigid body, body frame: a_p = a_axle + dw x r_p + w x (w x r_p), r_p = (forward, 0, along).
  const std::array<double, 3> r{params_.mount_forward_m, 0.0, params_.mount_along_m};
  const auto cross = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return std::array<double, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  const std::array<double, 3> tangential = cross(b.rate_accel_radps2, r);
  const std::array<double, 3> centripetal = cross(b.rate_radps, cross(b.rate_radps, r));
  std::array<double, 3> f{};
  for (std::size_t i = 0; i < 3; ++i) f[i] = b.axle_specific_force_mps2[i] + tangential[i] + centripetal[i];
  return f;
}

ImuSample ImuModel::update(const PlantState& state, const PlantKinematics& kinematics,
                           const std::optional<BodyMotion>& body) {
  const double bandwidth_scale = std::sqrt(0.5 / params_.sample_period_s);
  const double gyro_sigma = params_.gyro_noise_density * bandwidth_scale;
  const double accel_sigma = params_.accel_noise_density * bandwidth_scale;
  // Planar: the yaw rate about the world vertical seen on the pitched body axes (x forward,
  // z up the body): x reads -dpsi sin th_b, z reads dpsi cos th_b.
  const std::array<double, 3> rate =
      body ? body->rate_radps
           : std::array<double, 3>{-state.dpsi * std::sin(state.theta_b), state.dtheta_b,
                                   state.dpsi * std::cos(state.theta_b)};
  std::array<double, 3> force = body ? true_specific_force(*body) : true_specific_force(state, kinematics);
  if (params_.misalignment_rad != 0.0) {
    // The chip's x axis is the body's x pitched forward (towards -z) by the misalignment.
    const double c = std::cos(params_.misalignment_rad), s = std::sin(params_.misalignment_rad);
    force = {c * force[0] - s * force[2], force[1], s * force[0] + c * force[2]};
  }

  ImuSample now;
  for (std::size_t i = 0; i < 3; ++i) {
    now.gyro_radps[i] = quantise_to_lsb(rate[i] + params_.gyro_bias_radps[i] + gyro_sigma * noise_.next(),
                                        kGyroLsbRadps);
    now.accel_mps2[i] = quantise_to_lsb(
        force[i] + params_.accel_bias_mps2[i] + accel_sigma * noise_.next(), kAccelLsbMps2);
  }
  now.fresh = true;

  if (params_.latency_ticks == 0) return now;
  // Before the line has filled, the oldest sample there is stands in for the missing past.
  if (!primed_) {
    std::fill(delay_line_.begin(), delay_line_.end(), now);
    primed_ = true;
  }
  delay_line_[head_] = now;
  if (++head_ == delay_line_.size()) head_ = 0;
  return delay_line_[head_];
}

}  // namespace twip::sim
