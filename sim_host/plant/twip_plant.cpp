#include "sim_host/plant/twip_plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim_host/plant/concave_impact.hpp"

namespace twip::sim {
namespace {

constexpr int kMaxEventsPerSubstep = 16;
constexpr double kWedgeSpeed_mps = 1e-4;  // slower than this after a valley impact: wedged
constexpr std::size_t kEventReserve = 4096;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool finite_state(const PlantState& s) {
  return std::isfinite(s.theta_w) && std::isfinite(s.theta_b) && std::isfinite(s.dtheta_w) &&
         std::isfinite(s.dtheta_b) && std::isfinite(s.psi) && std::isfinite(s.dpsi);
}

}  // namespace

TwipPlant::TwipPlant(const PlantConfig& config, double initial_contact_x_m,
                     const PlantState& initial)
    : config_(config) {
  const PlantRobotParams& p = config.robot;
  if (const char* bad = p.validate())
    require(false, std::string("robot parameter ") + bad + " is invalid");
  require(config.model != DynamicsModel::kMujoco, "the MuJoCo model is not a TwipPlant (make_sim_plant builds it)");
  require(config.substeps >= 1, "substeps must be >= 1");
  require(config.tick_s > 0.0 && std::isfinite(config.tick_s), "tick_s must be > 0");
  const MotorParams& m = config.motor;
  require(m.torque_limit_nm > 0.0 && std::isfinite(m.torque_limit_nm),
          "motor torque_limit_nm must be > 0");
  require(m.lag_tau_s >= 0.0 && std::isfinite(m.lag_tau_s), "motor lag_tau_s must be >= 0");
  require(m.coulomb_nm >= 0.0 && std::isfinite(m.coulomb_nm), "motor coulomb_nm must be >= 0");
  require(m.coulomb_width_radps > 0.0 && std::isfinite(m.coulomb_width_radps),
          "motor coulomb_width_radps must be > 0");
  require(finite_state(initial) && std::isfinite(initial_contact_x_m),
          "initial state must be finite");
  const std::string violation = terrain_violation(config.terrain, p.r);
  require(violation.empty(), "terrain: " + violation);

  coef_ = PlantCoefficients{twip::InertiaTermsT<double>::from(p), p.r, p.c_w, 2.0 * m.coulomb_nm,
                            1.0 / m.coulomb_width_radps, twip::YawTermsT<double>::from(p)};
  lag_factor_ = m.lag_tau_s > 0.0 ? -std::expm1(-config.tick_s / m.lag_tau_s) : 1.0;
  y_ = Y{initial.theta_w, initial.theta_b, initial.dtheta_w, initial.dtheta_b, initial_contact_x_m,
         initial.psi,     initial.dpsi};
  const bool paper = config.model == DynamicsModel::kPaper;
  if (config.terrain.kind == TerrainKind::kHarmonic) {
    require(
        initial_contact_x_m >= kHarmonicCheckMin_m && initial_contact_x_m <= kHarmonicCheckMax_m,
        "initial contact x is outside the checked harmonic range [-100, 100] m");
    ground_.emplace(config.terrain);
    anchors_.resize(ground_->term_count());
  } else {
    path_.emplace(config.terrain, p.r, paper, nullptr);
    double s = 0.0;
    piece_ = path_->locate_contact_x(initial_contact_x_m, &s);
    if (piece_ < 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "initial contact x = %.4g m is not reachable: the wheel would cut into the "
                    "ground of a concave corner",
                    initial_contact_x_m);
      require(false, buf);
    }
    s0_ = s - p.r * initial.theta_w;
  }
  events_.reserve(kEventReserve);
  state_ = initial;
  update_kinematics(y_, centre_velocity(), config.tick_s / config.substeps);
  kin_.ddtheta_w_radps2 = kin_.ddtheta_b_radps2 = 0.0;
  kin_.axle_accel_x_mps2 = kin_.axle_accel_z_mps2 = 0.0;
}

PathGeometry TwipPlant::harmonic_geometry(const GroundPoint& g) const {
  // cos(alpha) = 1/sqrt(1+z'^2), sin(alpha) = z' cos(alpha): no trig of alpha itself.
  const double inv = 1.0 / std::sqrt(1.0 + g.dz * g.dz);
  if (config_.model == DynamicsModel::kPaper) return PathGeometry{g.dz * inv, inv, 0.0, 1.0};
  const double kappa_g = g.ddz_pm * inv * inv * inv;
  return PathGeometry{g.dz * inv, inv, kappa_g, 1.0 - coef_.r_m * kappa_g};
}

// dx/dt = r dth_w cos(alpha) / (1 - r kappa_g): ds/dx = sqrt(1+z'^2) (1 - r kappa_g). The
// paper model has den = 1: its contact moves along the local slope at r dth_w.
namespace {
double contact_x_rate(double r, const PathGeometry& g, double inv_den, double dtheta_w) {
  return r * g.cos_a * inv_den * dtheta_w;
}
}  // namespace

GroundPoint TwipPlant::ground_at(double x) {
  if (x != anchor_x_) {
    ground_->anchor(x, anchors_.data());
    anchor_x_ = x;
  }
  return ground_->near(x, x, anchors_.data());
}

PathGeometry TwipPlant::path_geometry(int piece, double theta_w) const {
  const PathPiece& p = path_->pieces()[static_cast<std::size_t>(piece)];
  if (!p.is_arc) return PathGeometry{p.sin_a, p.cos_a, 0.0, 1.0};
  const double a = p.alpha_rad - (path_s(theta_w) - p.s_begin) / coef_.r_m;
  return PathGeometry{std::sin(a), std::cos(a), -1.0 / coef_.r_m, 1.0};
}

template <typename F>
TwipPlant::Y TwipPlant::rk4(const Y& y, double h, F&& f, Friction* fi) {
  auto add = [](const Y& s, const Y& d, double c) {
    return Y{s.tw + c * d.tw, s.tb + c * d.tb, s.dtw + c * d.dtw, s.dtb + c * d.dtb,
             s.x + c * d.x,   s.ps + c * d.ps, s.dps + c * d.dps};
  };
  Friction f1, f2, f3, f4;
  const Y k1 = f(y, &f1);
  const Y k2 = f(add(y, k1, 0.5 * h), &f2);
  const Y k3 = f(add(y, k2, 0.5 * h), &f3);
  const Y k4 = f(add(y, k3, h), &f4);
  fi->planar = h / 6.0 * (f1.planar + 2.0 * (f2.planar + f3.planar) + f4.planar);
  fi->yaw = h / 6.0 * (f1.yaw + 2.0 * (f2.yaw + f3.yaw) + f4.yaw);
  const double c = h / 6.0;
  return Y{y.tw + c * (k1.tw + 2.0 * (k2.tw + k3.tw) + k4.tw),
           y.tb + c * (k1.tb + 2.0 * (k2.tb + k3.tb) + k4.tb),
           y.dtw + c * (k1.dtw + 2.0 * (k2.dtw + k3.dtw) + k4.dtw),
           y.dtb + c * (k1.dtb + 2.0 * (k2.dtb + k3.dtb) + k4.dtb),
           y.x + c * (k1.x + 2.0 * (k2.x + k3.x) + k4.x),
           y.ps + c * (k1.ps + 2.0 * (k2.ps + k3.ps) + k4.ps),
           y.dps + c * (k1.dps + 2.0 * (k2.dps + k3.dps) + k4.dps)};
}

void TwipPlant::add_friction(const Friction& f) {
  friction_impulse_.planar += f.planar;
  friction_impulse_.yaw += f.yaw;
}

TwipPlant::Y TwipPlant::rk4_harmonic(const Y& y, double h, MotorTorques tau, Friction* fi) {
  // Ground and theta_b trig are anchored at the substep start; stages rotate from there.
  ground_at(y.x);
  const SinCos tb0 = exact_sincos(y.tb);
  auto f = [&](const Y& s, Friction* fric) {
    const PathGeometry g = harmonic_geometry(ground_->near(s.x, y.x, anchors_.data()));
    const SinCos b = near_sincos(tb0, y.tb, s.tb - y.tb);
    const Accelerations a = generalised_accelerations(coef_, g, b.s, b.c, s.dtw, s.dtb, s.dps, tau);
    *fric = Friction{a.friction_nm, a.friction_yaw_nm};
    return Y{s.dtw,   s.dtb, a.ddtheta_w, a.ddtheta_b, contact_x_rate(coef_.r_m, g, a.inv_kappa_den, s.dtw),
             s.dps, a.ddpsi};
  };
  return rk4(y, h, f, fi);
}

TwipPlant::Y TwipPlant::rk4_path(const Y& y, int piece, double h, MotorTorques tau, Friction* fi) {
  // The piece's own formulas are used even past its end, so a crossing can be root-found.
  const SinCos tb0 = exact_sincos(y.tb);
  auto f = [&](const Y& s, Friction* fric) {
    const SinCos b = near_sincos(tb0, y.tb, s.tb - y.tb);
    const Accelerations a = generalised_accelerations(coef_, path_geometry(piece, s.tw), b.s, b.c,
                                                      s.dtw, s.dtb, s.dps, tau);
    *fric = Friction{a.friction_nm, a.friction_yaw_nm};
    return Y{s.dtw, s.dtb, a.ddtheta_w, a.ddtheta_b, 0.0, s.dps, a.ddpsi};
  };
  return rk4(y, h, f, fi);
}

void TwipPlant::step(const std::array<double, 2>& tau_cmd_nm) {
  const double limit = config_.motor.torque_limit_nm;
  for (std::size_t i = 0; i < 2; ++i) {
    if (!std::isfinite(tau_cmd_nm[i])) throw std::invalid_argument("torque command is not finite");
    const double sat = std::clamp(tau_cmd_nm[i], -limit, limit);
    lagged_nm_[i] += lag_factor_ * (sat - lagged_nm_[i]);
  }
  const MotorTorques tau{lagged_nm_[0] + lagged_nm_[1], lagged_nm_[1] - lagged_nm_[0]};
  const int n = config_.substeps;
  const double h = config_.tick_s / n;
  const double t0 = static_cast<double>(ticks_) * config_.tick_s;
  const Y tick_start = y_;
  friction_impulse_ = Friction{};
  Y start = y_;
  std::array<double, 2> v0{};
  for (int i = 0; i < n; ++i) {
    start = y_;
    if (i == n - 1) v0 = centre_velocity();
    event_t_s_ = t0 + i * h;
    if (ground_) {
      Friction fi;
      y_ = rk4_harmonic(y_, h, tau, &fi);
      add_friction(fi);
    } else {
      substep_path(h, tau);
    }
  }
  ++ticks_;
  // Per wheel F_L,R = planar / 2 -+ yaw / (2 k): the inverse of planar = F_L + F_R,
  // yaw = k (F_R - F_L).
  const double planar_half = 0.5 * (friction_impulse_.planar / config_.tick_s);
  const double yaw_half = 0.5 * (friction_impulse_.yaw / config_.tick_s) / coef_.yaw.k_track;
  applied_nm_[0] = lagged_nm_[0] - (planar_half - yaw_half);
  applied_nm_[1] = lagged_nm_[1] - (planar_half + yaw_half);
  state_ = PlantState{y_.tw, y_.tb, y_.dtw, y_.dtb, y_.ps, y_.dps};
  // The plane track is for plots only: trapezoid of the path speed along the heading.
  const double r = coef_.r_m;
  const double half_tick = 0.5 * config_.tick_s;
  kin_.plane_x_m += half_tick * r * (tick_start.dtw * std::cos(tick_start.ps) + y_.dtw * std::cos(y_.ps));
  kin_.plane_y_m += half_tick * r * (tick_start.dtw * std::sin(tick_start.ps) + y_.dtw * std::sin(y_.ps));
  update_kinematics(start, v0, h);
}

std::array<double, 2> TwipPlant::centre_velocity() {
  const PathGeometry g =
      ground_ ? harmonic_geometry(ground_at(y_.x)) : path_geometry(piece_, y_.tw);
  const double v = coef_.r_m * y_.dtw;
  return {v * g.cos_a, v * g.sin_a};
}

void TwipPlant::substep_path(double h, MotorTorques tau) {
  const std::vector<PathPiece>& pieces = path_->pieces();
  // After kMaxEventsPerSubstep crossings in one substep the rest is taken on one piece;
  // put the wheel back on the piece that holds it.
  const int last = static_cast<int>(pieces.size()) - 1;
  while (!wedged_ && piece_ < last &&
         path_s(y_.tw) > pieces[static_cast<std::size_t>(piece_)].s_end)
    ++piece_;
  while (!wedged_ && piece_ > 0 && path_s(y_.tw) < pieces[static_cast<std::size_t>(piece_)].s_begin)
    --piece_;
  double remaining = h;
  for (int events = 0; remaining > 0.0; ++events) {
    if (wedged_) {
      substep_wedged(remaining, tau);
      if (wedged_) return;
    }
    Friction fi;
    const Y y1 = rk4_path(y_, piece_, remaining, tau, &fi);
    const PathPiece& p = pieces[static_cast<std::size_t>(piece_)];
    const double s1 = path_s(y1.tw);
    if ((s1 <= p.s_end && s1 >= p.s_begin) || events >= kMaxEventsPerSubstep) {
      y_ = y1;
      add_friction(fi);
      return;
    }
    // Locate the boundary crossing in time (Illinois regula falsi on the RK4 step length).
    const bool forward = s1 > p.s_end;
    const double b = forward ? p.s_end : p.s_begin;
    const double tol_s = 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(b));
    double lo = 0.0, g_lo = path_s(y_.tw) - b, hi = remaining, g_hi = s1 - b;
    double hm = 0.0;
    Y ym = y_;
    int side = 0;
    for (int it = 0; it < 100 && g_lo != 0.0; ++it) {
      hm = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
      ym = rk4_path(y_, piece_, hm, tau, &fi);
      const double gm = path_s(ym.tw) - b;
      if (std::fabs(gm) <= tol_s || hi - lo < 1e-17) break;
      if ((gm > 0.0) == (g_hi > 0.0)) {
        hi = hm;
        g_hi = gm;
        if (side == -1) g_lo *= 0.5;
        side = -1;
      } else {
        lo = hm;
        g_lo = gm;
        if (side == 1) g_hi *= 0.5;
        side = 1;
      }
    }
    if (hm > 0.0) add_friction(fi);
    y_ = ym;
    y_.tw = (b - s0_) / coef_.r_m;  // exactly on the boundary
    remaining -= hm;
    event_t_s_ += hm;
    cross_boundary(forward);
  }
}

void TwipPlant::log_event(ContactEvent::Kind kind, double corner_x, double loss, const Y& before) {
  events_.push_back(ContactEvent{kind, event_t_s_, corner_x, loss,
                                 PlantState{before.tw, before.tb, before.dtw, before.dtb, before.ps, before.dps},
                                 PlantState{y_.tw, y_.tb, y_.dtw, y_.dtb, y_.ps, y_.dps}});
}

void TwipPlant::cross_boundary(bool forward) {
  const std::vector<PathPiece>& pieces = path_->pieces();
  const int from = piece_, to = forward ? piece_ + 1 : piece_ - 1;
  const PathPiece& pf = pieces[static_cast<std::size_t>(from)];
  const PathPiece& pt = pieces[static_cast<std::size_t>(to)];
  const PathPiece& joint = pieces[static_cast<std::size_t>(std::min(from, to))];
  const Y before = y_;
  piece_ = to;
  if (pf.is_arc) log_event(ContactEvent::Kind::kConvexPivotEnd, pf.ax, 0.0, before);
  if (pt.is_arc) log_event(ContactEvent::Kind::kConvexPivotStart, pt.ax, 0.0, before);
  if (joint.end == PathPiece::Boundary::kSlopeJump) {
    log_event(ContactEvent::Kind::kSlopeJump, joint.end_corner_x_m, 0.0, before);
  }
  if (joint.end != PathPiece::Boundary::kConcaveKink) return;
  const auto& t = coef_.terms;
  const ImpactVelocities v =
      concave_impact(config_.robot, y_.tb, y_.dtw, y_.dtb, pf.alpha_rad, pt.alpha_rad);
  const double ke0 = kinetic_energy_j(t, y_.tb, pf.alpha_rad, y_.dtw, y_.dtb);
  y_.dtw = v.dtheta_w;
  y_.dtb = v.dtheta_b;
  log_event(ContactEvent::Kind::kConcaveImpact, joint.end_corner_x_m,
            ke0 - kinetic_energy_j(t, y_.tb, pt.alpha_rad, y_.dtw, y_.dtb), before);
  const double out_speed = (forward ? 1.0 : -1.0) * coef_.r_m * y_.dtw;
  if (out_speed > kWedgeSpeed_mps) return;
  // Too slow to leave the valley (or heading back into the old segment): the wheel stops,
  // touching both segments; the body keeps its angular momentum about the axle.
  const Y impacted = y_;
  const double ke1 = kinetic_energy_j(t, y_.tb, pt.alpha_rad, y_.dtw, y_.dtb);
  y_.dtb += t.m12 * std::cos(y_.tb + pt.alpha_rad) * y_.dtw / t.m11;
  y_.dtw = 0.0;
  wedged_ = true;
  piece_ = std::max(from, to);  // the kink is at the start of piece_
  log_event(ContactEvent::Kind::kWedgeStart, joint.end_corner_x_m,
            ke1 - kinetic_energy_j(t, y_.tb, pt.alpha_rad, 0.0, y_.dtb), impacted);
}

void TwipPlant::substep_wedged(double h, MotorTorques tau) {
  // Leave the corner when the wheel, free on one side, would accelerate out of it.
  const std::vector<PathPiece>& pieces = path_->pieces();
  const PathPiece& fwd = pieces[static_cast<std::size_t>(piece_)];
  const PathPiece& back = pieces[static_cast<std::size_t>(piece_ - 1)];
  const PathGeometry gf{fwd.sin_a, fwd.cos_a, 0.0, 1.0}, gb{back.sin_a, back.cos_a, 0.0, 1.0};
  const Y before = y_;
  const double sb = std::sin(y_.tb), cb = std::cos(y_.tb);
  if (generalised_accelerations(coef_, gf, sb, cb, 0.0, y_.dtb, y_.dps, tau).ddtheta_w > 0.0) {
    wedged_ = false;
  } else if (generalised_accelerations(coef_, gb, sb, cb, 0.0, y_.dtb, y_.dps, tau).ddtheta_w < 0.0) {
    wedged_ = false;
    piece_ -= 1;
  }
  if (!wedged_) {
    log_event(ContactEvent::Kind::kWedgeEnd, back.end_corner_x_m, 0.0, before);
    return;
  }
  // Wheel held (theta_w fixed; the wheels may still roll apart and turn the robot in place):
  // the body swings about a fixed axle, m11 ddth_b - n12 sin th_b - j_pitch s c dpsi^2 = -u.
  const auto& t = coef_.terms;
  const auto& yw = coef_.yaw;
  struct Rates {
    double ddtb, ddps;
    Friction fric;
  };
  auto f = [&](double tb, double dtb, double dps) {
    Rates out{0.0, 0.0, Friction{}};
    const double spin = yw.k_track * dps;
    if (coef_.coulomb_total_nm != 0.0) {
      const double half = 0.5 * coef_.coulomb_total_nm;
      const double left = half * std::tanh((-dtb - spin) * coef_.inv_coulomb_width);
      const double right = half * std::tanh((-dtb + spin) * coef_.inv_coulomb_width);
      out.fric = Friction{left + right, yw.k_track * (right - left)};
    }
    const double s = std::sin(tb), c = std::cos(tb);
    const double u = tau.planar_nm + coef_.c_w * dtb - out.fric.planar;
    out.ddtb = (t.n12 * s + yw.j_pitch * s * c * dps * dps - u) / t.m11;
    out.ddps = (yw.k_track * tau.diff_nm - coef_.c_w * yw.k_track * spin - out.fric.yaw -
                2.0 * yw.j_pitch * s * c * dtb * dps) /
               (yw.j0 + yw.j_pitch * s * s);
    return out;
  };
  const Rates a1 = f(y_.tb, y_.dtb, y_.dps);
  const Rates a2 =
      f(y_.tb + 0.5 * h * y_.dtb, y_.dtb + 0.5 * h * a1.ddtb, y_.dps + 0.5 * h * a1.ddps);
  const Rates a3 = f(y_.tb + 0.5 * h * (y_.dtb + 0.5 * h * a1.ddtb), y_.dtb + 0.5 * h * a2.ddtb,
                     y_.dps + 0.5 * h * a2.ddps);
  const Rates a4 = f(y_.tb + h * (y_.dtb + 0.5 * h * a2.ddtb), y_.dtb + h * a3.ddtb,
                     y_.dps + h * a3.ddps);
  const double d1 = y_.dtb, d2 = y_.dtb + 0.5 * h * a1.ddtb, d3 = y_.dtb + 0.5 * h * a2.ddtb,
               d4 = y_.dtb + h * a3.ddtb;
  const double p1 = y_.dps, p2 = y_.dps + 0.5 * h * a1.ddps, p3 = y_.dps + 0.5 * h * a2.ddps,
               p4 = y_.dps + h * a3.ddps;
  y_.tb += h / 6.0 * (d1 + 2.0 * (d2 + d3) + d4);
  y_.dtb += h / 6.0 * (a1.ddtb + 2.0 * (a2.ddtb + a3.ddtb) + a4.ddtb);
  y_.ps += h / 6.0 * (p1 + 2.0 * (p2 + p3) + p4);
  y_.dps += h / 6.0 * (a1.ddps + 2.0 * (a2.ddps + a3.ddps) + a4.ddps);
  add_friction(Friction{
      h / 6.0 * (a1.fric.planar + 2.0 * (a2.fric.planar + a3.fric.planar) + a4.fric.planar),
      h / 6.0 * (a1.fric.yaw + 2.0 * (a2.fric.yaw + a3.fric.yaw) + a4.fric.yaw)});
}

void TwipPlant::update_kinematics(const Y& last_start, const std::array<double, 2>& v0,
                                  double h_last) {
  const double r = coef_.r_m;
  double sa, ca;
  if (ground_) {
    const GroundPoint gp = ground_at(y_.x);
    ca = 1.0 / std::sqrt(1.0 + gp.dz * gp.dz);
    sa = gp.dz * ca;
    kin_.contact_x_m = y_.x;
    kin_.x_m = y_.x - r * sa;
    kin_.z_m = gp.z_m + r * ca;
  } else {
    const ContactPath::Point p = path_->at(piece_, path_s(y_.tw));
    sa = p.sin_a;
    ca = p.cos_a;
    kin_.contact_x_m = p.contact_x;
    kin_.x_m = p.cx;
    kin_.z_m = p.cz;
  }
  kin_.alpha_rad = std::atan2(sa, ca);
  kin_.wheel_yaw_angle_rad = coef_.yaw.k_track * y_.ps;
  kin_.wheel_yaw_rate_radps = coef_.yaw.k_track * y_.dps;
  const double inv_h = 1.0 / h_last;
  kin_.ddtheta_w_radps2 = (y_.dtw - last_start.dtw) * inv_h;
  kin_.ddtheta_b_radps2 = (y_.dtb - last_start.dtb) * inv_h;
  kin_.axle_accel_x_mps2 = (r * y_.dtw * ca - v0[0]) * inv_h;
  kin_.axle_accel_z_mps2 = (r * y_.dtw * sa - v0[1]) * inv_h;
  kin_.axle_lateral_accel_mps2 = r * y_.dtw * y_.dps;
}

std::array<double, 2> TwipPlant::accelerations(const PlantState& s, double tau_planar_nm) const {
  const PathGeometry g =
      ground_ ? harmonic_geometry(ground_->at(y_.x)) : path_geometry(piece_, y_.tw);
  const Accelerations a =
      generalised_accelerations(coef_, g, std::sin(s.theta_b), std::cos(s.theta_b), s.dtheta_w,
                                s.dtheta_b, s.dpsi, MotorTorques{tau_planar_nm, 0.0});
  return {a.ddtheta_w, a.ddtheta_b};
}

const PlantState& TwipPlant::state() const { return state_; }
const PlantKinematics& TwipPlant::kinematics() const { return kin_; }
double TwipPlant::time_s() const { return static_cast<double>(ticks_) * config_.tick_s; }
const std::array<double, 2>& TwipPlant::applied_torque_nm() const { return applied_nm_; }
const std::vector<ContactEvent>& TwipPlant::events() const { return events_; }
const PlantConfig& TwipPlant::config() const { return config_; }

double TwipPlant::energy_j() const {
  const auto& t = coef_.terms;
  const PlantRobotParams& p = config_.robot;
  const double sb = std::sin(y_.tb);
  const double yaw_j = coef_.yaw.j0 + coef_.yaw.j_pitch * sb * sb;
  return kinetic_energy_j(t, y_.tb, kin_.alpha_rad, y_.dtw, y_.dtb) + 0.5 * yaw_j * y_.dps * y_.dps +
         (p.m_w + p.m_b) * p.g * kin_.z_m + t.n12 * std::cos(y_.tb);
}

}  // namespace twip::sim
