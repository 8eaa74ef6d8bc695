#pragma once
// The ground z(x) of a scenario: evaluation of the harmonic series (eq 11) and the load-time
// check of eq (12)/(13) that every terrain kind must pass before a plant is built on it.

#include <string>
#include <vector>

#include "sim_host/plant/near_sincos.hpp"
#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

// Height, slope and second derivative of the ground at one x.
struct GroundPoint {
  double z_m = 0.0;
  double dz = 0.0;      // dz/dx
  double ddz_pm = 0.0;  // d2z/dx2, 1/m
};

// z(x) = a0/2 + sum A cos|sin(k x + phase), k = 2 pi / wavelength (eq 11). One sincos per
// term gives z, z' and z'' together, so the integrator evaluates the ground once per stage.
// Within a substep the integrator evaluates it near an anchor x0 whose per-term sincos it
// holds (near_sincos.hpp), so the library sincos runs once per term per substep.
class HarmonicGround {
 public:
  explicit HarmonicGround(const TerrainSpec& spec);
  GroundPoint at(double x_m) const;

  std::size_t term_count() const { return terms_.size(); }
  // anchors[i] = sincos of term i's argument at x0.
  void anchor(double x0_m, SinCos* anchors) const {
    for (std::size_t i = 0; i < terms_.size(); ++i) {
      anchors[i] = exact_sincos(terms_[i].k_pm * x0_m + terms_[i].phase_rad);
    }
  }
  GroundPoint near(double x_m, double x0_m, const SinCos* anchors) const {
    GroundPoint g{offset_m_, 0.0, 0.0};
    for (std::size_t i = 0; i < terms_.size(); ++i) {
      const Term& t = terms_[i];
      add(t, near_sincos(anchors[i], t.k_pm * x0_m + t.phase_rad, t.k_pm * (x_m - x0_m)), g);
    }
    return g;
  }

 private:
  struct Term {
    double amplitude_m;
    double k_pm;  // 2 pi / wavelength
    double phase_rad;
    bool is_sin;
  };
  static void add(const Term& t, const SinCos& sc, GroundPoint& g) {
    const double ak = t.amplitude_m * t.k_pm;
    if (t.is_sin) {
      g.z_m += t.amplitude_m * sc.s;
      g.dz += ak * sc.c;
      g.ddz_pm -= ak * t.k_pm * sc.s;
    } else {
      g.z_m += t.amplitude_m * sc.c;
      g.dz -= ak * sc.s;
      g.ddz_pm -= ak * t.k_pm * sc.c;
    }
  }
  double offset_m_;
  std::vector<Term> terms_;
};

// Harmonic terrain is checked on this x range (m) with a grid of kHarmonicGridPerWavelength
// points per shortest wavelength; a robot driven outside it is on unchecked ground.
inline constexpr double kHarmonicCheckMin_m = -100.0;
inline constexpr double kHarmonicCheckMax_m = 100.0;
inline constexpr int kHarmonicGridPerWavelength = 400;
// Bounds on a harmonic ground that keep its validation (and every plant step) bounded in
// time: at most kHarmonicMaxTerms terms x 800 000 grid points. A wavelength below 0.1 m is
// surface texture, not ground the rigid-wheel contact describes: eq (12) allows it at most
// lambda^2 / (4 pi^2 r) of amplitude, 2.4 mm for the paper's wheel.
inline constexpr double kHarmonicMinWavelength_m = 0.1;
inline constexpr double kHarmonicMaxTerms = 32;

// "" when the terrain is valid, else one line naming the x of the violation:
// |slope| <= alpha_max everywhere (eq 12/13), radius of curvature >= the wheel radius where
// the ground is concave (eq 12), and piecewise segments long enough for the wheel to sit
// between their concave corners. Also rejects malformed specs (non-finite values,
// non-increasing x, fewer than two points, a wavelength below kHarmonicMinWavelength_m,
// more than kHarmonicMaxTerms terms).
std::string terrain_violation(const TerrainSpec& spec,
                              double wheel_radius_m = PlantRobotParams{}.r);

}  // namespace twip::sim
