#include "sim_host/mujoco/mjcf_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace twip::sim {

namespace {

// Numbers in the XML at 17 significant digits: the compiled model holds the robot's
// doubles exactly.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(std::initializer_list<double> v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ' ';
    s += num(x);
  }
  return s;
}

std::string contact_attrs(const MujocoParams& p) {
  // condim 3: sliding friction only, so rolling costs nothing, as in the planar plant.
  return " condim=\"3\" friction=\"" + vec({p.friction, 0.0, 0.0}) + "\" solref=\"" +
         vec({p.solref_timeconst_s, p.solref_dampratio}) + "\" solimp=\"" +
         vec({p.solimp_dmin, p.solimp_dmax, p.solimp_width_m}) + "\"";
}

std::string wheel(const PlantConfig& c, const char* name, const char* hinge, double y) {
  const PlantRobotParams& r = c.robot;
  const MujocoParams& p = c.mujoco;
  // Each wheel half of the pair's mass and axle inertia; across its diameter a thin disc's
  // I/2 (the planar model does not need it; it only matters for yaw and roll).
  const double iw = 0.5 * r.I_w;
  return "      <body name=\"" + std::string(name) + "\" pos=\"" + vec({0.0, y, 0.0}) + "\">\n" +
         "        <joint name=\"" + hinge + "\" type=\"hinge\" axis=\"0 1 0\" damping=\"" +
         num(0.5 * r.c_w) + "\" frictionloss=\"" + num(c.motor.coulomb_nm) + "\"/>\n" +
         "        <inertial pos=\"0 0 0\" mass=\"" + num(0.5 * r.m_w) + "\" diaginertia=\"" +
         vec({0.5 * iw, iw, 0.5 * iw}) + "\"/>\n" +
         "        <geom name=\"" + name + "_tyre\" type=\"ellipsoid\" size=\"" +
         vec({r.r, 0.5 * p.wheel_width_m, r.r}) +
         "\" contype=\"2\" conaffinity=\"1\" rgba=\"0.15 0.15 0.15 1\"" +
         contact_attrs(p) + "/>\n" + "      </body>\n";
}

}  // namespace

HfieldScale hfield_scale(const GroundStrip& g) {
  if (g.z_m.empty()) return {};
  const auto [lo, hi] = std::minmax_element(g.z_m.begin(), g.z_m.end());
  return HfieldScale{*lo, std::max(*hi - *lo, 1e-3)};
}

std::vector<float> mjcf_hfield_data(const GroundStrip& g) {
  const HfieldScale s = hfield_scale(g);
  std::vector<float> out(g.z_m.size());
  for (std::size_t i = 0; i < g.z_m.size(); ++i)
    out[i] = static_cast<float>((g.z_m[i] - s.base_z_m) / s.size_z_m);
  return out;
}

std::string mjcf_model(const PlantConfig& c, const GroundGrid& g) {
  const PlantRobotParams& r = c.robot;
  const MujocoParams& p = c.mujoco;
  std::string x = "<mujoco model=\"twip\">\n";
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  // Euler (semi-implicit, joint damping implicit): MuJoCo's default and its most tested
  // path with contacts; elliptic cones: the friction cone itself, not a pyramid.
  x += "  <option timestep=\"" + num(p.timestep_s) + "\" gravity=\"" + vec({0.0, 0.0, -r.g}) +
       "\" integrator=\"Euler\" cone=\"elliptic\" solver=\"Newton\" iterations=\"" +
       std::to_string(p.solver_iterations) + "\" tolerance=\"" + num(p.solver_tolerance) +
       "\">\n    <flag energy=\"enable\"/>\n  </option>\n";
  const std::string ground_attrs =
      " contype=\"1\" conaffinity=\"2\" rgba=\"0.55 0.5 0.4 1\"" + contact_attrs(p) + "/>";
  std::string ground;
  if (g.plane) {
    // Normal of z = x tan(slope) + y tan(cross).
    const double nx = -std::tan(g.slope_rad), ny = -std::tan(g.cross_slope_rad);
    const double n = std::sqrt(nx * nx + ny * ny + 1.0);
    ground = "    <geom name=\"" + std::string(kMjGround) + "\" type=\"plane\" size=\"0 0 1\" zaxis=\"" +
             vec({nx / n, ny / n, 1.0 / n}) + "\"" + ground_attrs;
  } else {
    const double half_x = 0.5 * g.dx_m * (g.ncol - 1);
    x += "  <asset>\n";
    for (std::size_t w = 0; w < 2; ++w) {
      const HfieldScale s = hfield_scale(g.strips[w]);
      x += "    <hfield name=\"terrain_" + std::to_string(w) + "\" nrow=\"" + std::to_string(g.nrow) +
           "\" ncol=\"" + std::to_string(g.ncol) + "\" size=\"" +
           vec({half_x, g.half_width_m, s.size_z_m, 0.5}) + "\"/>\n";
      ground += std::string(w == 0 ? "" : "\n") + "    <geom name=\"" + (w == 0 ? kMjGroundLeft : kMjGroundRight) +
                "\" type=\"hfield\" hfield=\"terrain_" + std::to_string(w) + "\" pos=\"" +
                vec({g.x0_m + half_x, g.strips[w].y_m, s.base_z_m}) + "\"" + ground_attrs;
    }
    x += "  </asset>\n";
  }
  x += "  <worldbody>\n" + ground + "\n";
  // The chassis frame is at the axle: body pitch theta_b is its rotation about y, the CoM
  // l_c up its z axis. Collisions: only tyre against ground (contype/conaffinity bits).
  x += "    <body name=\"" + std::string(kMjChassis) + "\" pos=\"0 0 0\">\n";
  if (p.free_body) {
    x += "      <freejoint name=\"root\"/>\n";
  } else {
    x += "      <joint name=\"root_x\" type=\"slide\" axis=\"1 0 0\"/>\n";
    x += "      <joint name=\"root_z\" type=\"slide\" axis=\"0 0 1\"/>\n";
    x += "      <joint name=\"root_pitch\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  }
  x += "      <inertial pos=\"" + vec({0.0, 0.0, r.l_c}) + "\" mass=\"" + num(r.m_b) +
       "\" diaginertia=\"" + vec({p.body_roll_inertia, r.I_b, r.I_bz}) + "\"/>\n";
  x += "      <geom type=\"box\" size=\"" + vec({0.08, 0.5 * r.track_m - p.wheel_width_m, r.l_c}) +
       "\" pos=\"" + vec({0.0, 0.0, r.l_c}) + "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.4 0.8 1\"/>\n";
  x += "      <site name=\"" + std::string(kMjImuSite) + "\" pos=\"0 0 0.05\"/>\n";
  x += wheel(c, "wheel_left", kMjHingeLeft, 0.5 * r.track_m);
  x += wheel(c, "wheel_right", kMjHingeRight, -0.5 * r.track_m);
  x += "    </body>\n  </worldbody>\n";
  const std::string range = vec({-c.motor.torque_limit_nm, c.motor.torque_limit_nm});
  x += "  <actuator>\n";
  x += "    <motor name=\"motor_left\" joint=\"" + std::string(kMjHingeLeft) +
       "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" + range + "\"/>\n";
  x += "    <motor name=\"motor_right\" joint=\"" + std::string(kMjHingeRight) +
       "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" + range + "\"/>\n";
  x += "  </actuator>\n";
  x += "  <sensor>\n";
  x += "    <gyro name=\"gyro\" site=\"" + std::string(kMjImuSite) + "\"/>\n";
  x += "    <accelerometer name=\"accel\" site=\"" + std::string(kMjImuSite) + "\"/>\n";
  x += "    <jointpos name=\"encoder_left\" joint=\"" + std::string(kMjHingeLeft) + "\"/>\n";
  x += "    <jointpos name=\"encoder_right\" joint=\"" + std::string(kMjHingeRight) + "\"/>\n";
  x += "  </sensor>\n</mujoco>\n";
  return x;
}

}  // namespace twip::sim
