#pragma once
// One wheel motor's feedback as its driver reports it: the encoder count of the wheel
// relative to the body, phi = theta_w - theta_b (DESIGN.md section 3), and the driver's
// velocity estimate of dphi/dt.
//
// Count: floor(phi * counts_per_rev / 2 pi) + initial_count, wrapping in int32 like a
// hardware counter. 8192 counts per wheel revolution is the protocol's motor encoder
// (2048-line quadrature on a direct-drive hub motor: 0.77 mrad, 82 um at r = 0.107 m).
// Velocity: the true dphi/dt plus white noise, through a first-order low-pass (the
// driver's own estimator, e.g. an ODrive PLL of ~500 rad/s bandwidth, is of that order).

#include <cstdint>

#include "firmware/protocol/motor_mapping.hpp"
#include "hal/types/sensor_frame.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/sensors/gaussian_noise.hpp"

namespace twip::sim {

class WheelEncoderModel {
 public:
  struct Params {
    int32_t counts_per_rev = protocol::left_motor_defaults().encoder_cpr;  // counts per wheel revolution: the protocol
                                          // MotorParams default (gear 1)
    int32_t initial_count = 0;            // count at phi = 0; near INT32_MAX exercises the wrap
    double velocity_noise_radps = 0.02;   // rad/s, std of the white noise before the low-pass
    double velocity_filter_tau_s = 0.002; // s, low-pass time constant of the driver's estimate
    double sample_period_s = 0.001;       // s, one sample per control tick

    const char* validate() const;
  };

  WheelEncoderModel(const Params& params, uint64_t seed);

  void reset(uint64_t seed);
  // `yaw_lead_rad`, `yaw_lead_radps`: this wheel's angle and rate beyond the mean theta_w
  // from the turn, +k psi for the right wheel, -k psi for the left (PlantKinematics).
  WheelSample update(const PlantState& state, double yaw_lead_rad = 0.0, double yaw_lead_radps = 0.0);

  const Params& params() const { return params_; }

 private:
  Params params_;
  GaussianNoise noise_;
  double velocity_filtered_ = 0.0;
  int32_t last_count_ = 0;
  bool primed_ = false;
};

}  // namespace twip::sim
