#include "firmware/protocol/motor_mapping.hpp"

#include <cmath>

namespace twip::protocol {
namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

float sign(const MotorParams& p) { return p.direction < 0 ? -1.0f : 1.0f; }

// Negation modulo 2^32: defined for INT32_MIN too, unlike -x on int32_t.
int32_t apply_direction(const MotorParams& p, int32_t count) {
  if (p.direction >= 0) return count;
  return static_cast<int32_t>(0u - static_cast<uint32_t>(count));
}

}  // namespace

const char* MotorParams::validate() const {
  if (node_id > kMaxMotorNodeId) return "node_id";
  if (!std::isfinite(gear_ratio) || !(gear_ratio > 0.0f)) return "gear_ratio";
  if (direction != 1 && direction != -1) return "direction";
  if (encoder_cpr <= 0) return "encoder_cpr";
  return nullptr;
}

float motor_torque_from_wheel(const MotorParams& p, float wheel_torque_nm) {
  return sign(p) * wheel_torque_nm / p.gear_ratio;
}

float wheel_torque_from_motor(const MotorParams& p, float motor_torque_nm) {
  return sign(p) * motor_torque_nm * p.gear_ratio;
}

float wheel_rate_from_motor(const MotorParams& p, float motor_vel_turns_per_s) {
  return sign(p) * motor_vel_turns_per_s * kTwoPi / p.gear_ratio;
}

float motor_rate_from_wheel(const MotorParams& p, float wheel_rate_radps) {
  return sign(p) * wheel_rate_radps * p.gear_ratio / kTwoPi;
}

int32_t wheel_count_from_motor(const MotorParams& p, int32_t shadow_count) {
  return apply_direction(p, shadow_count);
}

int32_t motor_count_from_wheel(const MotorParams& p, int32_t wheel_count) {
  return apply_direction(p, wheel_count);
}

float wheel_counts_per_rev(const MotorParams& p) {
  return static_cast<float>(p.encoder_cpr) * p.gear_ratio;
}

float motor_pos_turns_from_count(const MotorParams& p, int32_t shadow_count) {
  return static_cast<float>(shadow_count) / static_cast<float>(p.encoder_cpr);
}

int32_t motor_count_from_pos_turns(const MotorParams& p, float pos_turns) {
  constexpr float kWrap = 4294967296.0f;  // 2^32
  const float counts = std::nearbyint(pos_turns * static_cast<float>(p.encoder_cpr));
  if (!std::isfinite(counts)) return 0;
  if (counts >= -2147483648.0f && counts < 2147483648.0f) return static_cast<int32_t>(counts);
  // Beyond int32 the float is a multiple of 256 counts, so the wrap below is exact.
  float wrapped = std::fmod(counts, kWrap);
  if (wrapped < 0.0f) wrapped += kWrap;
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<int64_t>(wrapped)));
}

WheelSample wheel_sample_from_motor(const MotorParams& p, int32_t shadow_count, float motor_vel_turns_per_s) {
  WheelSample w;
  w.count = wheel_count_from_motor(p, shadow_count);
  w.velocity_radps = wheel_rate_from_motor(p, motor_vel_turns_per_s);
  w.fresh = true;
  return w;
}

}  // namespace twip::protocol
