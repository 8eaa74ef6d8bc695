#pragma once
// WheelOdometry: absolute wheel angle theta_w = phi + theta_b and its rate, from the motor
// encoders (which measure phi, the wheel relative to the body) and the estimated pitch.
//
//   WheelOdometry odo(WheelOdometry::Params{});               // params.validate() == nullptr
//   const WheelOdometryEstimate w = odo.update(frame.wheel, att.theta_b_rad, att.dtheta_b_radps);
//   // w.theta_w_rad, w.dtheta_w_radps; path position is r * w.theta_w_rad
//
// phi is the mean of the two wheels. Counts are int32 and wrap: each tick's difference is
// taken modulo 2^32 (a jump of less than 2^31 counts per tick is unambiguous) and accumulated
// in int64, so the angle is continuous across INT32_MAX; phi = counts * 2 pi / counts_per_rev,
// starting from the first sample's count modulo one revolution: an encoder that reports phi
// from 0 gives the true theta_w, and one that powers up near INT32_MAX does not start phi at
// 1.6e6 rad, where a float resolves only 0.125 rad.
//
// Rate: a complementary filter of the two rate sources. The driver's velocity is smooth and
// immediate but may carry a scale error or offset; the count difference is exact on average
// but quantised (2 pi / 8192 per ms is 0.77 rad/s). The filter integrates the driver velocity
// and pulls the integral onto the counted angle with gain kc:
//   rate = v_driver + kc (phi_counted - phi_filtered),  phi_filtered += dt * rate,
// so above kc the rate is the driver's, below kc it is the count's (an offset in v_driver is
// removed exactly in steady state). With use_driver_velocity = false it reduces to a
// first-order low pass of the count rate with bandwidth kc.

#include <array>
#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip {

struct WheelOdometryEstimate {
  float theta_w_rad = 0.0f;     // absolute wheel angle, phi + theta_b
  float dtheta_w_radps = 0.0f;  // absolute wheel rate, dphi + dtheta_b
  float phi_rad = 0.0f;         // mean wheel angle relative to the body
  float dphi_radps = 0.0f;      // filtered mean relative rate
  bool valid = false;           // false: an input was non-finite; the state was held
};

class WheelOdometry {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    int32_t counts_per_rev = 8192;    // encoder counts per wheel revolution (after gearing)
    float count_gain_radps = 30.0f;   // rad/s, kc: crossover between count rate and driver rate
    bool use_driver_velocity = true;  // false: rate from counts alone
    const char* validate() const;
  };

  explicit WheelOdometry(const Params& params);
  void reset();
  WheelOdometryEstimate update(const std::array<WheelSample, kWheelCount>& wheels,
                               float theta_b_rad, float dtheta_b_radps);
  int64_t counts_sum() const {
    return counts_sum_;
  }  // left + right unwrapped counts, from the start
  uint32_t rejected_count() const { return rejected_; }

 private:
  Params params_;
  float rad_per_count_;
  std::array<int32_t, kWheelCount> last_count_{};
  int64_t counts_sum_ = 0;
  float lead_rad_ = 0.0f;  // phi_filtered - phi_counted, kept small so float never loses phi
  WheelOdometryEstimate est_;
  bool primed_ = false;
  uint32_t rejected_ = 0;
};

}  // namespace twip
