#pragma once
// Renders firmware/control/lqr_gains.hpp from a design (host only).
//
// Usage: std::string text = twip::lqr::render_gains_header(design, command_line);

#include <string>

#include "sim_host/tools/lqr_design/lqr_design.hpp"

namespace twip::lqr {

struct Design {
  RobotParamsT<double> robot;  // the robot designed for (its c_w unused: the design's c_w)
  Vec4 q_diag;   // state weights of eq (28), x = [theta_b, dtheta_b, theta_w, dtheta_w]
  double r;      // torque weight of eq (28)
  double c_w;    // N m s/rad, damping in the linearised model
  Gain k;        // tau = +k (x - x_ref)
};

// The CARE design for `robot` (the paper's: RobotParamsT<double>{}).
Design design_for_robot(const RobotParamsT<double>& robot, const Vec4& q_diag, double r, double c_w);

std::string render_gains_header(const Design& design, const std::string& command);

}  // namespace twip::lqr
