#pragma once
// Sliding-mode balancing and tracking controller, eq (17)-(20), with a boundary layer.
//
// Usage:
//   twip::Smc smc{robot, twip::Smc::Params{}};       // paper: c = [15, 6, 0.5, 1], rho = 10
//   twip::ControllerOutput out = smc.update(input);  // plain SMC: theta_b_ref = 0, alpha = 0
//   // SmcEpe calls smc.law(input, theta_b_ref, its rate, alpha_hat) instead.
//
// s = c . (x - x_ref), x_ref = [theta_b_ref, 0, pos_ref / r, vel_ref / r]            (17)
// s_dot = c1 (dth_b - dth_b_ref) + c2 ddth_b + c3 (dth_w - dth_w_ref) + ddth_w - ddth_w_ref
// with ddth = f-hat + g-hat tau (twip_model.hpp). Asking s_dot = -rho sat(s / phi) gives
// tau = -(c g-hat)^-1 [c f-hat - c1 dth_b_ref - c3 dth_w_ref - ddth_w_ref + rho sat(s/phi)],
// which is eq (18) plus the reference-derivative terms eq (18) drops, and sat() instead of
// sgn(): inside |s| < phi the law is linear, s decays at rho / phi (20 1/s at the
// defaults), and the torque is continuous, so a 1 kHz loop does not chatter.
//
// c g-hat = ((m11 - c2 m22) + (1 - c2) m12 cos(b)) / Mbar(b), b = th_b + a, is -0.876 at
// upright but crosses zero at |b| = 45.3 deg for c2 = 6 (20 % of upright at 39.2 deg), where
// tau can no longer steer s. Where c2 would leave |c g-hat| below f = min_cg_fraction of its
// upright value k0, the law raises c2 to hold c g-hat at f k0 instead:
//   c2(b) = (m11 + m12 cos b - f k0 Mbar(b)) / (m22 + m12 cos b),
// 6.48 at the 48 deg that paper-sine's 33.6 deg descent needs, and s_dot gains
// dc2/db db/dt dth_b (db/dt taken as dth_b: the slope the model assumes is held). The
// status then says kModelGuarded; up to 39.2 deg the law is the fixed-c2 one, bit for bit.
// c2(b) stays above the tilt's singular c2*(b) = (m11 + m12 cos b) / (m22 + m12 cos b) by
// construction (c g-hat = f k0 < 0), and the surface moves only at a tilt: its zero
// dynamics at upright are unchanged, and at the equilibrium lean of a slope (SmcEpe's closed
// loop on the model, rho / phi = 10 1/s included) the poles are -27.9, -10, -7.7, -0.54 1/s
// on a 33.6 deg descent (b = 48 deg) and -12.3 +- 6.8i, -10, -0.53 at 45 deg (b = 64 deg),
// where c2 = 6 with c g-hat floored (the earlier guard) did not even hold the robot (37-92
// rad/s^2 left at rest).
// Past |b| = 90 deg (lying down) c2 stays and c g-hat is floored at f k0.
// On s = 0 the linearised zero dynamics with the paper's c have eigenvalues
// -5.946 +- 4.447i and -0.560 1/s (stable; independent of c_w). They need c2 above
// (m11 + m12) / (m22 + m12), which moves with the robot (sliding_surface.hpp): for_robot()
// gives any robot the surface with these zero dynamics, validate() rejects a c that is not
// stable on the robot or is singular inside min_singular_tilt_rad.

#include "firmware/control/controller_io.hpp"
#include "firmware/control/sliding_surface.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

class Smc {
 public:
  struct Params {
    float c1 = SurfaceGains{}.c1;  // 1/s, pitch-error weight of s (paper Sec IV: 15)
    float c2 = SurfaceGains{}.c2;  // -, pitch-rate weight of s (paper Sec IV: 6)
    float c3 = SurfaceGains{}.c3;  // 1/s, wheel-angle-error weight of s (paper Sec IV: 0.5)
    float rho = 10.0f;     // rad/s^2, switching gain eq (20) (paper: 10 for plain SMC)
    float phi = 0.5f;      // rad/s, boundary-layer width: sat(s / phi) replaces sgn(s)
    float min_cg_fraction = 0.2f;  // -, |c g-hat| is held at or above this fraction of its
                                   // upright value (c2 raised, past 90 deg floored)
    float min_singular_tilt_rad = 0.5236f;  // rad, 30 deg: c g-hat keeps its upright sign at
                                            // least this far (the paper's surface: 45.3 deg)

    // The surface with the paper's zero dynamics on `robot` (surface_for_robot).
    static Params for_robot(const RobotParams& robot);
    SurfaceGains surface() const { return SurfaceGains{c1, c2, c3}; }
    // nullptr, or the first bad field: the robot's, "c1".."c3" (surface_fault: zero dynamics
    // unstable on `robot`, or c g-hat singular inside min_singular_tilt_rad), "rho", ...
    const char* validate(const RobotParams& robot) const;
  };

  // `robot`: the model f-hat, g-hat is built from (masses, inertias, r, c_w).
  Smc(const RobotParams& robot, const Params& params);
  void reset() {}  // stateless
  // The paper's plain SMC: theta_b_ref = 0 and the model at alpha = 0.
  ControllerOutput update(const ControllerInput& in) const { return law(in, 0.0f, 0.0f, 0.0f); }
  // The law with a given pitch reference (and its rate) and the slope the model assumes.
  ControllerOutput law(const ControllerInput& in, float theta_b_ref, float theta_b_ref_rate,
                       float alpha_model) const;

 private:
  Params p_;
  float r_m_;    // m, wheel radius
  float c_w_;    // N m s/rad, the model's wheel damping
  InertiaTerms m_;
  float cg_floor_;  // rad/s^2 per N m, signed: c g-hat at upright times min_cg_fraction
  // c2 and dc2/d(th_b + a) at tilt `beta` with cos(beta) = cb and Mbar(beta) = mbar.
  struct HeldC2 {
    float c2;         // -, p_.c2 or the raised c2 that holds c g-hat at cg_floor_
    float dc2_dbeta;  // 1/rad, 0 where c2 = p_.c2
  };
  HeldC2 held_c2(float beta, float cb, float mbar) const;
};

}  // namespace twip
