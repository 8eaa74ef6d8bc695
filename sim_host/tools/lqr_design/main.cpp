// lqr_design: solves the CARE for the balancing LQR and writes the firmware gains header.
//   lqr_design [--q q1,q2,q3,q4] [--r R] [--c-w C] [--robot KEY=V,...] [--out FILE]
// Defaults are the paper's Q = diag(5,0,300,0), R = 10, c_w = 0 and robot; --robot changes
// fields of the robot (m_w, m_b, I_b, I_w, r, l_c, g in SI units, e.g. m_b=31.5516). Without
// --out the header goes to stdout.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim_host/tools/lqr_design/gains_header.hpp"

namespace {

double parse_number(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw std::runtime_error("bad number for " + what + ": '" + text + "'");
  return v;
}

twip::lqr::Vec4 parse_q(const std::string& text) {
  twip::lqr::Vec4 q;
  std::stringstream ss(text);
  std::string item;
  int n = 0;
  while (std::getline(ss, item, ',')) {
    if (n == 4) throw std::runtime_error("--q takes exactly 4 comma-separated weights");
    q(n++) = parse_number(item, "--q");
  }
  if (n != 4) throw std::runtime_error("--q takes exactly 4 comma-separated weights");
  for (int i = 0; i < 4; ++i)
    if (!(q(i) >= 0.0)) throw std::runtime_error("--q weights must be >= 0");
  return q;
}

// Applies "m_b=31.5,l_c=0.3" to the paper's robot.
twip::RobotParamsT<double> parse_robot(const std::string& text) {
  twip::RobotParamsT<double> robot;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::runtime_error("--robot takes KEY=VALUE items, got '" + item + "'");
    const std::string key = item.substr(0, eq);
    const double v = parse_number(item.substr(eq + 1), "--robot " + key);
    double* field = key == "m_w"   ? &robot.m_w
                    : key == "m_b" ? &robot.m_b
                    : key == "I_b" ? &robot.I_b
                    : key == "I_w" ? &robot.I_w
                    : key == "r"   ? &robot.r
                    : key == "l_c" ? &robot.l_c
                    : key == "g"   ? &robot.g
                                   : nullptr;
    if (field == nullptr) throw std::runtime_error("--robot: unknown key '" + key + "' (m_w, m_b, I_b, I_w, r, l_c, g)");
    *field = v;
  }
  if (const char* bad = robot.validate()) throw std::runtime_error(std::string("--robot: bad ") + bad);
  return robot;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    twip::lqr::Vec4 q;
    q << 5.0, 0.0, 300.0, 0.0;
    double r = 10.0;
    double c_w = 0.0;
    twip::RobotParamsT<double> robot;
    std::string out_path;
    std::string command = "lqr_design";
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + arg);
      const std::string value = argv[++i];
      if (arg == "--q") {
        q = parse_q(value);
      } else if (arg == "--r") {
        r = parse_number(value, "--r");
      } else if (arg == "--c-w") {
        c_w = parse_number(value, "--c-w");
        if (!(c_w >= 0.0)) throw std::runtime_error("--c-w must be >= 0");
      } else if (arg == "--robot") {
        robot = parse_robot(value);
      } else if (arg == "--out") {
        out_path = value;
        continue;  // the output path is not part of the design, keep it out of the banner
      } else {
        throw std::runtime_error("unknown option " + arg);
      }
      command += " " + arg + " " + value;
    }
    const auto design = twip::lqr::design_for_robot(robot, q, r, c_w);
    const std::string text = twip::lqr::render_gains_header(design, command);
    if (out_path.empty()) {
      std::cout << text;
    } else {
      std::ofstream f(out_path);
      f << text;
      if (!f) throw std::runtime_error("cannot write " + out_path);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "lqr_design: " << e.what() << "\n";
    return 1;
  }
}
