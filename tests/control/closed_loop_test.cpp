#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "firmware/control/controllers.hpp"
#include "firmware/control/smc.hpp"
#include "firmware/control/reference_generator.hpp"
#include "firmware/control/torque_allocator.hpp"
#include "tests/control/direct_dynamics.hpp"

using twip::ControllerKind;

namespace {

struct Settling {
  double last_violation_s;  // last time |theta_b - theta_b*| >= 0.01 rad or |vel err| >= 0.01 m/s
  double max_tilt_rad;
  double final_pos_err_m;   // r theta_w - pos_ref at the end
  bool fell;
};

// A constant slope alpha, true state fed back (this checks the laws, not the estimators;
// SmcEpe gets the true slope and eq (27)'s equilibrium), 1 kHz ZOH torque through the
// allocator, plant = eq (1)-(2) by RK4 at 4 substeps per tick.
// The robot is the plant's and the one the controllers are built on (their params default to
// for_robot(robot)).
Settling run(ControllerKind kind, double theta_b0, float speed_mps, double duration_s, double alpha = 0.0,
             const twip::RobotParams& robot = twip::RobotParams{}, const twip::Controllers::Params* params = nullptr) {
  const auto plant = robot.as<double>();
  twip::Controllers ctl{robot, params != nullptr ? *params : twip::Controllers::Params::for_robot(robot)};
  twip::ReferenceGenerator ref{twip::ReferenceGenerator::Params{}};
  twip::TorqueAllocator alloc{twip::TorqueAllocator::Params{}};
  ref.reset(0.0f);
  twip::Command cmd;
  cmd.target_speed_mps = speed_mps;
  Eigen::Vector4d x(theta_b0, 0.0, 0.0, 0.0);
  const double dt = 0.001;
  const auto m = twip::InertiaTermsT<double>::from(plant);
  const double theta_eq = std::asin(m.n22 * std::sin(alpha) / m.n12);  // eq (10)
  Settling s{0.0, 0.0, 0.0, false};
  bool saturated = false;
  for (int k = 0; k * dt < duration_s; ++k) {
    const twip::Reference r = ref.update(cmd);
    const double vel_err = plant.r * x(3) - r.vel_mps;
    if (std::fabs(x(0) - theta_eq) >= 0.01 || std::fabs(vel_err) >= 0.01) s.last_violation_s = k * dt;
    s.final_pos_err_m = plant.r * x(2) - r.pos_m;
    s.max_tilt_rad = std::fmax(s.max_tilt_rad, std::fabs(x(0)));
    if (std::fabs(x(0)) > 1.2) {
      s.fell = true;
      break;
    }
    twip::ControllerInput in;
    in.theta_b_rad = float(x(0));
    in.dtheta_b_radps = float(x(1));
    in.theta_w_rad = float(x(2));
    in.dtheta_w_radps = float(x(3));
    in.pos_ref_m = r.pos_m;
    in.vel_ref_mps = r.vel_mps;
    in.acc_ref_mps2 = r.acc_mps2;
    in.theta_b_eq_rad = float(theta_eq);
    in.alpha_hat_rad = float(alpha);
    in.saturated = saturated;
    const auto a = alloc.update(ctl.update(kind, in).tau_nm);
    saturated = a.saturated();
    const double tau = a.tau_nm;
    const double h = dt / 4.0;
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector4d k1 = twip::test::direct_xdot(plant, x, alpha, tau);
      const Eigen::Vector4d k2 = twip::test::direct_xdot(plant, x + 0.5 * h * k1, alpha, tau);
      const Eigen::Vector4d k3 = twip::test::direct_xdot(plant, x + 0.5 * h * k2, alpha, tau);
      const Eigen::Vector4d k4 = twip::test::direct_xdot(plant, x + h * k3, alpha, tau);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return s;
}

}  // namespace

TEST_CASE("from theta_b = 0.2 rad on flat ground each controller settles (true-state feedback)") {
  struct Case {
    ControllerKind kind;
    const char* name;
    double settle_s;
  };
  // GIVEN the paper's start (0.2 rad lean) and its 0.3 m/s run, and a run to standstill
  for (const float speed : {0.0f, 0.3f}) {
    for (const Case c : {Case{ControllerKind::kLqr, "lqr", 3.0}, Case{ControllerKind::kSmc, "smc", 6.0},
                         Case{ControllerKind::kSmcEpe, "smc-epe", 6.0}}) {
      const Settling s = run(c.kind, 0.2, speed, 12.0);
      MESSAGE(std::string(c.name) << " at " << speed << " m/s: settled (|theta_b| < 0.01 rad, |vel err| < 0.01 m/s) after "
                     << s.last_violation_s << " s, max tilt " << s.max_tilt_rad << " rad");
      CAPTURE(c.name);
      CAPTURE(speed);
      // THEN it never falls and stays inside the band from the settling time on
      CHECK_FALSE(s.fell);
      CHECK(s.last_violation_s < c.settle_s);
    }
  }
}

TEST_CASE("on a 10 deg slope with the true slope as alpha-hat SmcEpe settles with no position error") {
  const double alpha = 10.0 * M_PI / 180.0;
  // GIVEN the robot started upright on the slope, asked to stand still
  const Settling epe = run(ControllerKind::kSmcEpe, 0.0, 0.0f, 12.0, alpha);
  const Settling smc = run(ControllerKind::kSmc, 0.0, 0.0f, 12.0, alpha);
  MESSAGE("10 deg slope: smc-epe settled after " << epe.last_violation_s << " s, final position error "
          << epe.final_pos_err_m << " m; smc final position error " << smc.final_pos_err_m << " m");
  // THEN SmcEpe reaches the equilibrium pitch and the reference position
  CHECK_FALSE(epe.fell);
  CHECK(epe.last_violation_s < 6.0);
  CHECK(std::fabs(epe.final_pos_err_m) < 0.001);
  // while plain Smc, whose surface wants theta_b = 0, stands off the reference
  CHECK_FALSE(smc.fell);
  CHECK(std::fabs(smc.final_pos_err_m) > 0.05);
}

TEST_CASE("a body 40 % lighter: the paper's surface tips it over at release, the surface for the robot settles it") {
  // GIVEN m_b x0.6 as plant and controller model (issue 12: smc and smc-epe fell at 0.4 s)
  twip::RobotParams light;
  light.m_b *= 0.6f;
  twip::Controllers::Params paper_surface = twip::Controllers::Params::for_robot(light);
  for (twip::Smc::Params* p : {&paper_surface.smc, &paper_surface.smc_epe.smc}) {
    p->c1 = 15.0f;
    p->c2 = 6.0f;
    p->c3 = 0.5f;
  }
  // THEN validate() refuses the paper's c on it
  CHECK(std::string(paper_surface.validate(light)) == "smc");
  CHECK(std::string(paper_surface.smc.validate(light)) == "c2");
  for (const ControllerKind kind : {ControllerKind::kSmc, ControllerKind::kSmcEpe}) {
    CAPTURE(static_cast<int>(kind));
    // WHEN released at 0.2 rad with the paper's c: the body falls within half a second
    const Settling old = run(kind, 0.2, 0.3f, 3.0, 0.0, light, &paper_surface);
    CHECK(old.fell);
    CHECK(old.last_violation_s < 0.5);
    // WHEN with the surface designed for the robot (for_robot): it settles as on the paper's robot
    const Settling now = run(kind, 0.2, 0.3f, 12.0, 0.0, light);
    MESSAGE("m_b x0.6: paper c falls after " << old.last_violation_s << " s; for_robot settled after "
                                             << now.last_violation_s << " s");
    CHECK_FALSE(now.fell);
    CHECK(now.last_violation_s < 6.0);
  }
}
