#pragma once
// The TWIP plant: planar dynamics on a terrain, two motors, fixed-step RK4 with
// `substeps` substeps per control tick and the torque command held over the tick.

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "sim_host/plant/contact_path.hpp"
#include "sim_host/plant/plant_config.hpp"
#include "sim_host/plant/plant_dynamics.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/terrain.hpp"

namespace twip::sim {

// A concave-corner impact (plastic) or a convex-corner pivot start/end, as logged.
struct ContactEvent {
  // kSlopeJump: the paper model crossing a corner (slope switches, velocities unchanged).
  // kWedgeStart/End: the wheel comes to rest in a concave corner touching both segments
  // (README.md, "Wedged in a valley"), and leaves it.
  enum class Kind {
    kConcaveImpact,
    kConvexPivotStart,
    kConvexPivotEnd,
    kSlopeJump,
    kWedgeStart,
    kWedgeEnd
  };
  Kind kind = Kind::kConcaveImpact;
  double t_s = 0.0;            // time of the event
  double corner_x_m = 0.0;     // x of the corner
  double energy_loss_j = 0.0;  // kinetic energy lost (impacts; 0 for pivots)
  PlantState before{};         // state just before the event
  PlantState after{};          // state just after it (velocities jump at impacts)
};

class TwipPlant {
 public:
  // Throws std::invalid_argument with a one-line reason if the config or the terrain is
  // invalid (eq 12/13 violations name the x where they happen).
  TwipPlant(const PlantConfig& config, double initial_contact_x_m, const PlantState& initial);

  // Advance one control tick with the per-motor torque commands [left, right] (forward
  // positive) held: their sum drives the planar rows, their difference the yaw.
  void step(const std::array<double, 2>& tau_cmd_nm);

  const PlantState& state() const;
  const PlantKinematics& kinematics() const;
  double time_s() const;
  // Per-motor torque actually applied over the last tick (after saturation, lag, friction).
  const std::array<double, 2>& applied_torque_nm() const;
  const std::vector<ContactEvent>& events() const;
  // Total mechanical energy (kinetic, yaw included, + potential), J.
  double energy_j() const;
  const PlantConfig& config() const;

  // Generalised accelerations [ddtheta_w, ddtheta_b] at state s and planar torque tau (Nm,
  // before friction), with the ground geometry under the wheel now (for linearisation).
  std::array<double, 2> accelerations(const PlantState& s, double tau_planar_nm) const;

 private:
  // Integration state: the plant state plus the contact x (harmonic ground only).
  struct Y {
    double tw, tb, dtw, dtb, x, ps, dps;
  };
  // Friction torque (planar, yaw) at one RK4 stage, or its integral over a step.
  struct Friction {
    double planar = 0.0;
    double yaw = 0.0;
  };
  template <typename F>
  static Y rk4(const Y& y, double h, F&& derivative, Friction* friction_impulse);
  Y rk4_harmonic(const Y& y, double h, MotorTorques tau, Friction* friction_impulse);
  Y rk4_path(const Y& y, int piece, double h, MotorTorques tau, Friction* friction_impulse);
  PathGeometry harmonic_geometry(const GroundPoint& g) const;
  GroundPoint ground_at(double x);  // exact, through the anchors (kept for the next substep)
  PathGeometry path_geometry(int piece, double theta_w) const;
  double path_s(double theta_w) const { return coef_.r_m * theta_w + s0_; }
  void substep_path(double h, MotorTorques tau);
  void substep_wedged(double h, MotorTorques tau);
  void add_friction(const Friction& f);
  void cross_boundary(bool forward);
  void log_event(ContactEvent::Kind kind, double corner_x, double loss, const Y& before);
  std::array<double, 2> centre_velocity();  // world (x, z) velocity of the axle
  void update_kinematics(const Y& last_substep_start, const std::array<double, 2>& v0,
                         double h_last);

  PlantConfig config_;
  PlantCoefficients coef_{};
  std::optional<HarmonicGround> ground_;  // harmonic terrain
  std::vector<SinCos> anchors_;           // per-term sincos at anchor_x_
  double anchor_x_ = std::numeric_limits<double>::quiet_NaN();
  std::optional<ContactPath> path_;  // flat and piecewise terrain
  Y y_{};
  int piece_ = 0;           // current piece of path_
  double s0_ = 0.0;         // path arc length s = r theta_w + s0
  bool wedged_ = false;     // wheel at rest in the concave kink at the start of piece_
  double event_t_s_ = 0.0;  // time of the substep being integrated (for the event log)
  long ticks_ = 0;
  double lag_factor_ = 1.0;  // 1 - exp(-tick / lag): the discrete first-order lag per tick
  std::array<double, 2> lagged_nm_{};
  std::array<double, 2> applied_nm_{};
  Friction friction_impulse_{};  // integral of the friction torques over the current tick
  PlantState state_{};
  PlantKinematics kin_{};
  std::vector<ContactEvent> events_;
};

}  // namespace twip::sim
