#pragma once
// What every balancing controller reads and returns (Lqr, Smc, SmcEpe, and later kinds).
//
// Usage: fill a ControllerInput from the estimators and the ReferenceGenerator each tick,
// pass it to Controllers::update(kind, input), hand ControllerOutput::tau_nm (the planar
// torque, sum of both motors) to the TorqueAllocator.

#include <cstdint>

namespace twip {

struct ControllerInput {
  float theta_b_rad = 0.0f;       // estimated body pitch, forward positive
  float dtheta_b_radps = 0.0f;    // estimated pitch rate
  float theta_w_rad = 0.0f;       // estimated absolute wheel angle
  float dtheta_w_radps = 0.0f;    // estimated absolute wheel rate
  float pos_ref_m = 0.0f;         // path position reference (theta_w_ref = pos_ref / r)
  float vel_ref_mps = 0.0f;       // path speed reference
  float acc_ref_mps2 = 0.0f;      // path acceleration reference
  float theta_b_eq_rad = 0.0f;    // EPE equilibrium pitch, eq (27): SmcEpe's theta_b_ref
  float theta_b_eq_rate_radps = 0.0f;  // its time derivative (0 if the EPE gives none)
  float alpha_hat_rad = 0.0f;     // slope estimate: SmcEpe evaluates f-hat, g-hat here
  // The allocator clipped or slew-limited the previous tick's torque. Lqr, Smc and SmcEpe
  // keep no integral state, so nothing can wind up and they ignore it; a controller kind
  // that integrates must freeze its integrator while this is set.
  bool saturated = false;
  // N m, the ground's torque on the wheel equation (WheelDisturbanceObserver): LqrEpe
  // feeds it forward and leans for it; the other kinds ignore it.
  float wheel_disturbance_nm = 0.0f;
  // rad/s, the wheels' yaw rate less the gyro's (0 when either is invalid): non-zero while one
  // wheel's path parts from the other's (a bump under it, a slip); LqrEpe's lean lead ignores
  // a slope change that only one wheel meets.
  float wheel_yaw_mismatch_radps = 0.0f;
};

enum class ControllerStatus : uint8_t {
  kOk = 0,
  kModelGuarded = 1,  // SMC: c2 would leave |c g-hat| below its floor: c2 raised (eq 18)
  kUnknownKind = 2,   // no controller of the requested kind: torque is zero
};

struct ControllerOutput {
  float tau_nm = 0.0f;           // planar torque demand, forward positive on the wheel
  float theta_b_ref_rad = 0.0f;  // pitch reference the law used (0 for Lqr and Smc)
  float surface = 0.0f;          // SMC sliding variable s of eq (17), rad/s; 0 for Lqr
  ControllerStatus status = ControllerStatus::kOk;
};

}  // namespace twip
