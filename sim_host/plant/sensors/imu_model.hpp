#pragma once
// The body IMU (BMI088-like 3-axis gyro + accelerometer) as the plant's sensor model. Body
// frame of hal/types/sensor_frame.hpp: x forward, y left, z up the body axis, so the
// pitch rate is gyro[1], the yaw rate shows on gyro[2] (and gyro[0] when pitched).
// The truth it reads: from a 3D plant (BodyMotion), the chassis's own 3-axis rate and the
// specific force at the mount; from the planar plant (roll 0), the rate (-dpsi sin th_b,
// dtheta_b, dpsi cos th_b) and the (x, z) specific force of the pitch plane, with the turn's
// centripetal acceleration v dpsi on y (PlantKinematics::axle_lateral_accel_mps2). Noise,
// bias, misalignment and latency are the same for both. Values are quantised to the LSBs of
// firmware/loop/sensor_scaling.hpp.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "firmware/estimation/attitude_estimator.hpp"
#include "hal/types/sensor_frame.hpp"
#include "sim_host/plant/body_motion.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/sensors/gaussian_noise.hpp"

namespace twip::sim {

class ImuModel {
 public:
  struct Params {
    double gyro_noise_density = 2.4435e-4;  // rad/s/sqrt(Hz): BMI088 0.014 deg/s/sqrt(Hz)
    double accel_noise_density = 1.7162e-3; // m/s^2/sqrt(Hz): BMI088 175 ug/sqrt(Hz)
    std::array<double, 3> gyro_bias_radps{};    // constant gyro offset, body axes
    std::array<double, 3> accel_bias_mps2{};    // constant accelerometer offset, body axes
    double mount_along_m = AttitudeEstimator::Params{}.imu_height_m;  // m, sensor position up the body axis from the axle
                                    // (the firmware's default, robots/wip-bot.toml [imu] height)
    double mount_forward_m = 0.0;   // m, sensor position ahead of the body axis (body x)
    // rad, the chip's axes pitched forward about body y against the body's: it reads the
    // body-frame specific force rotated by this angle (the pitch rate, along y, is unchanged)
    double misalignment_rad = 0.0;
    int latency_ticks = 0;          // samples arrive this many ticks late
    double sample_period_s = 0.001; // s, one sample per control tick
    double gravity_mps2 = 9.8;      // m/s^2, the plant's g (the truth the sensor feels)

    const char* validate() const;
  };

  // Per-sample noise std = density * sqrt(fs / 2): white noise of that one-sided density,
  // band-limited at the Nyquist frequency of the sample rate.
  ImuModel(const Params& params, uint64_t seed);

  void reset(uint64_t seed);
  // The sample delivered this tick, from the plant's state and kinematics at the tick start;
  // a 3D plant's body motion, when given, is the truth instead of the planar state.
  ImuSample update(const PlantState& state, const PlantKinematics& kinematics,
                   const std::optional<BodyMotion>& body = std::nullopt);

  // The noise-free, unquantised specific force at the mount point, body frame (x, y, z):
  // of the planar plant, and of a 3D plant's chassis.
  std::array<double, 3> true_specific_force(const PlantState& state,
                                            const PlantKinematics& kinematics) const;
  std::array<double, 3> true_specific_force(const BodyMotion& body) const;
  const Params& params() const { return params_; }

 private:
  Params params_;
  GaussianNoise noise_;
  std::vector<ImuSample> delay_line_;  // ring of latency_ticks + 1 samples
  std::size_t head_ = 0;
  bool primed_ = false;
};

// value -> nearest int16 count of `lsb` (saturating) -> count * lsb, as the chip reports it.
float quantise_to_lsb(double value, float lsb);

}  // namespace twip::sim
