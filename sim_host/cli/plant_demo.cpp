#include "sim_host/cli/plant_demo.hpp"

#include <cstdio>

#include "sim_host/sil/scenario_run.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace twip::sim {

namespace {

void print_row(std::ostream& out, const Scenario& s, const RunResult& r) {
  int impacts = 0, pivots = 0;
  double impact_loss = 0.0;
  for (const ContactEvent& e : r.events) {
    if (e.kind == ContactEvent::Kind::kConcaveImpact) {
      ++impacts;
      impact_loss += e.energy_loss_j;
    } else if (e.kind == ContactEvent::Kind::kConvexPivotStart) {
      ++pivots;
    }
  }
  char fell[32];
  if (r.fell) {
    std::snprintf(fell, sizeof fell, "%.3f", r.end_time_s);
  } else {
    std::snprintf(fell, sizeof fell, "no (%.0f s)", r.end_time_s);
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %6.2f %7.2f %6.2f %11s %8.3f %7d %6d %9.3f %8.3f\n",
                s.name.c_str(), s.initial.x_m, s.initial.theta_b_rad, s.initial.speed_mps, fell, r.end_x_m, impacts, pivots, impact_loss,
                r.end_energy_j - r.start_energy_j);
  out << line;
}

}  // namespace

void run_plant_demo(const std::string& scenario_dir, std::ostream& out) {
  out << "twip-sim plant demo: zero motor torque, sensors on, the paper's robot and terrains.\n"
         "An inverted pendulum without control falls; the table shows how fast and what the\n"
         "ground did meanwhile. ('twip-sim --help' for scenario runs.)\n\n";
  out << "scenario           x0_m th0_rad v0_mps   fell_at_s  x_end_m impacts pivots  impact_J     dE_J\n";
  struct Start {
    const char* file;
    bool as_in_file;  // else released at x0 with theta0 and speed v0
    double x0, theta0, v0;
  };
  // The files' own starts, a near-upright release, and two rolling starts that reach a
  // convex (p1, x = 1) and a concave (p2, x = 3) corner of the piecewise ground before falling.
  for (const Start& st : {Start{"paper-sine.toml", true, 0, 0, 0}, Start{"paper-sine.toml", false, 0.0, 0.01, 0.0},
                          Start{"paper-piecewise.toml", true, 0, 0, 0},
                          Start{"paper-piecewise.toml", false, 0.95, 0.0, 0.5},
                          Start{"paper-piecewise.toml", false, 2.9, 0.0, 0.5}}) {
    Scenario s = load_scenario(scenario_dir + "/" + st.file);
    s.controller = kNoController;
    if (!st.as_in_file) s.initial = InitialCondition{st.x0, st.theta0, 0.0, st.v0};
    print_row(out, s, run_scenario(s, zero_torque_controller(s), nullptr));
  }
  out << "\nfell_at_s: |theta_b| reached pi/2. dE_J: mechanical energy change (damping c_w and\n"
         "impacts remove energy; gravity's work is inside E).\n";
}

}  // namespace twip::sim
