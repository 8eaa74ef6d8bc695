#include "firmware/control/smc.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"
#include "firmware/model/twip_model.hpp"

namespace twip {
namespace {

// c g-hat at upright in the law's float arithmetic (check_surface has it in double).
float upright_cg(const InertiaTerms& m, float c2) {
  const float mbar = m.m11 * m.m22 - m.m12 * m.m12;
  return ((m.m11 - c2 * m.m22) + (1.0f - c2) * m.m12) / mbar;
}

}  // namespace

const char* Smc::Params::validate(const RobotParams& robot) const {
  if (const char* bad = robot.validate()) return bad;
  if (!positive_finite(c1)) return "c1";
  if (!positive_finite(c2)) return "c2";
  if (!positive_finite(c3)) return "c3";
  if (!positive_finite(rho)) return "rho";
  if (!positive_finite(phi)) return "phi";
  if (!(min_cg_fraction > 0.0f && min_cg_fraction <= 1.0f)) return "min_cg_fraction";
  if (!(min_singular_tilt_rad >= 0.0f && min_singular_tilt_rad <= 1.5708f)) return "min_singular_tilt_rad";
  // c2 <= (m11 + m12) / (m22 + m12) (4.996 for the paper robot) makes eq (18) singular at
  // upright and the zero dynamics unstable: the surface cannot be held there.
  return surface_fault(check_surface(robot, surface()), surface(), min_singular_tilt_rad);
}

Smc::Params Smc::Params::for_robot(const RobotParams& robot) {
  Params p;
  const SurfaceGains c = surface_for_robot(robot);
  p.c1 = c.c1;
  p.c2 = c.c2;
  p.c3 = c.c3;
  return p;
}

Smc::Smc(const RobotParams& robot, const Params& params)
    : p_(params),
      r_m_(robot.r),
      c_w_(robot.c_w),
      m_(InertiaTerms::from(robot)),
      cg_floor_(upright_cg(m_, params.c2) * params.min_cg_fraction) {}

Smc::HeldC2 Smc::held_c2(float beta, float cb, float mbar) const {
  if (!(cb > 0.0f)) return HeldC2{p_.c2, 0.0f};
  // c2 g1 + g2 = cg_floor_ solved for c2 (g1, g2 of eq 7, 9).
  const float num = m_.m11 + m_.m12 * cb - cg_floor_ * mbar;
  const float den = m_.m22 + m_.m12 * cb;
  const float c2 = num / den;
  if (!(c2 > p_.c2)) return HeldC2{p_.c2, 0.0f};
  const float dnum_dcb = m_.m12 + 2.0f * cg_floor_ * m_.m12 * m_.m12 * cb;  // dMbar/dcb = -2 m12^2 cb
  return HeldC2{c2, -std::sin(beta) * (dnum_dcb * den - num * m_.m12) / (den * den)};
}

ControllerOutput Smc::law(const ControllerInput& in, float theta_b_ref, float theta_b_ref_rate,
                          float alpha_model) const {
  const float inv_r = 1.0f / r_m_;
  const float th_w_ref = in.pos_ref_m * inv_r;
  const float dth_w_ref = in.vel_ref_mps * inv_r;
  const float ddth_w_ref = in.acc_ref_mps2 * inv_r;
  const TwipAffine d = twip_affine(m_, c_w_, in.theta_b_rad, in.dtheta_b_radps,
                                   in.dtheta_w_radps, alpha_model);
  const float beta = in.theta_b_rad + alpha_model;
  const HeldC2 h = held_c2(beta, std::cos(beta), d.mbar);
  const float s = p_.c1 * (in.theta_b_rad - theta_b_ref) + h.c2 * in.dtheta_b_radps +
                  p_.c3 * (in.theta_w_rad - th_w_ref) + (in.dtheta_w_radps - dth_w_ref);  // (17)
  const float cf = p_.c1 * in.dtheta_b_radps + h.c2 * d.f1 + p_.c3 * in.dtheta_w_radps + d.f2 +
                   h.dc2_dbeta * in.dtheta_b_radps * in.dtheta_b_radps;
  const float ref_terms = -p_.c1 * theta_b_ref_rate - p_.c3 * dth_w_ref - ddth_w_ref;
  float cg = h.c2 * d.g1 + d.g2;
  ControllerOutput out;
  if (h.c2 != p_.c2) out.status = ControllerStatus::kModelGuarded;
  // cg_floor_ carries the upright sign: a smaller projection on it means near-singular
  // (past 90 deg, or float rounding of the held value).
  if (!(cg * cg_floor_ >= cg_floor_ * cg_floor_)) {
    cg = cg_floor_;
    out.status = ControllerStatus::kModelGuarded;
  }
  const float ratio = s / p_.phi;
  const float sat = ratio > 1.0f ? 1.0f : (ratio < -1.0f ? -1.0f : ratio);
  out.tau_nm = -(cf + ref_terms + p_.rho * sat) / cg;  // (18) with reference terms
  out.theta_b_ref_rad = theta_b_ref;
  out.surface = s;
  return out;
}

}  // namespace twip
