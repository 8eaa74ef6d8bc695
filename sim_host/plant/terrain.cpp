#include "sim_host/plant/terrain.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "sim_host/plant/contact_path.hpp"

namespace twip::sim {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string slope_message(double slope_rad, double alpha_max_rad, const char* where) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "slope %.1f deg exceeds alpha_max %.1f deg at %s",
                slope_rad * kDeg, alpha_max_rad * kDeg, where);
  return buf;
}

std::string at_x(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "x = %.4g m", x);
  return buf;
}

// Scans the grid and names the worst point (a steepest slope or a sharpest valley), so the
// x reported is where the violation peaks, not where the grid first meets it.
std::string check_harmonic(const TerrainSpec& spec, double r) {
  if (static_cast<double>(spec.terms.size()) > kHarmonicMaxTerms) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "harmonic terrain has %zu terms, at most %.0f are allowed", spec.terms.size(),
                  kHarmonicMaxTerms);
    return buf;
  }
  for (const HarmonicTerm& t : spec.terms) {
    if (!(t.wavelength_m >= kHarmonicMinWavelength_m) || !std::isfinite(t.wavelength_m)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "harmonic term wavelength %.3g m is below %.3g m (surface texture, not ground)",
                    t.wavelength_m, kHarmonicMinWavelength_m);
      return buf;
    }
    if (!std::isfinite(t.amplitude_m) || !std::isfinite(t.phase_rad))
      return "harmonic term amplitude and phase must be finite";
  }
  if (!std::isfinite(spec.a0_m)) return "harmonic a0 must be finite";
  double lambda_min = kHarmonicCheckMax_m - kHarmonicCheckMin_m;
  for (const HarmonicTerm& t : spec.terms) lambda_min = std::min(lambda_min, t.wavelength_m);
  const double dx = lambda_min / kHarmonicGridPerWavelength;
  const HarmonicGround ground(spec);
  double worst_slope = 0.0, worst_slope_x = 0.0;
  double worst_rk = 0.0, worst_rk_x = 0.0;  // r * ground curvature where concave
  const long n = static_cast<long>(std::ceil((kHarmonicCheckMax_m - kHarmonicCheckMin_m) / dx));
  for (long i = 0; i <= n; ++i) {
    const double x = kHarmonicCheckMin_m + static_cast<double>(i) * dx;
    const GroundPoint g = ground.at(x);
    const double q = 1.0 + g.dz * g.dz;
    const double rk = r * g.ddz_pm / (q * std::sqrt(q));
    if (std::fabs(g.dz) > std::fabs(worst_slope)) {
      worst_slope = g.dz;
      worst_slope_x = x;
    }
    if (rk > worst_rk) {
      worst_rk = rk;
      worst_rk_x = x;
    }
  }
  if (std::atan(std::fabs(worst_slope)) > spec.alpha_max_rad) {
    return slope_message(std::atan(worst_slope), spec.alpha_max_rad, at_x(worst_slope_x).c_str());
  }
  if (worst_rk >= 1.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "radius of curvature %.3g m is below the wheel radius %.3g m at x = %.4g m",
                  r / worst_rk, r, worst_rk_x);
    return buf;
  }
  return "";
}

std::string check_piecewise(const TerrainSpec& spec, double r) {
  const auto& pts = spec.points;
  if (pts.size() < 2) return "piecewise terrain needs at least two points";
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!std::isfinite(pts[k].first) || !std::isfinite(pts[k].second)) {
      return "piecewise point " + std::to_string(k) + " is not finite";
    }
    if (k > 0 && !(pts[k].first > pts[k - 1].first)) {
      return "piecewise points must have increasing x (at " + at_x(pts[k].first) + ")";
    }
  }
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const double slope =
        std::atan2(pts[k + 1].second - pts[k].second, pts[k + 1].first - pts[k].first);
    if (std::fabs(slope) > spec.alpha_max_rad) {
      char where[120];
      std::snprintf(where, sizeof where, "x = %.4g m (segment to x = %.4g m)", pts[k].first,
                    pts[k + 1].first);
      return slope_message(slope, spec.alpha_max_rad, where);
    }
  }
  std::string error;
  const ContactPath path(spec, r, false, &error);
  return error;
}

}  // namespace

HarmonicGround::HarmonicGround(const TerrainSpec& spec) : offset_m_(0.5 * spec.a0_m) {
  for (const HarmonicTerm& t : spec.terms) {
    terms_.push_back(
        Term{t.amplitude_m, 2.0 * std::numbers::pi / t.wavelength_m, t.phase_rad, t.is_sin});
  }
}

GroundPoint HarmonicGround::at(double x_m) const {
  GroundPoint g{offset_m_, 0.0, 0.0};
  for (const Term& t : terms_) add(t, exact_sincos(t.k_pm * x_m + t.phase_rad), g);
  return g;
}

namespace {

bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

// Bit-for-bit the same ground (so a -0.0 phase is not taken for a +0.0 one).
bool same_ground(const TerrainSpec& a, const TerrainSpec& b) {
  if (a.kind != b.kind || !same_bits(a.flat_slope_rad, b.flat_slope_rad) || !same_bits(a.a0_m, b.a0_m) ||
      !same_bits(a.alpha_max_rad, b.alpha_max_rad) || a.terms.size() != b.terms.size() ||
      a.points.size() != b.points.size())
    return false;
  for (std::size_t i = 0; i < a.terms.size(); ++i) {
    const HarmonicTerm& u = a.terms[i];
    const HarmonicTerm& v = b.terms[i];
    if (u.is_sin != v.is_sin || !same_bits(u.amplitude_m, v.amplitude_m) ||
        !same_bits(u.wavelength_m, v.wavelength_m) || !same_bits(u.phase_rad, v.phase_rad))
      return false;
  }
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (!same_bits(a.points[i].first, b.points[i].first) || !same_bits(a.points[i].second, b.points[i].second))
      return false;
  return true;
}

std::string check_terrain(const TerrainSpec& spec, double wheel_radius_m) {
  if (!(spec.alpha_max_rad > 0.0) || !(spec.alpha_max_rad < 0.5 * std::numbers::pi)) {
    return "alpha_max must be in (0, 90) deg";
  }
  if (!(wheel_radius_m > 0.0) || !std::isfinite(wheel_radius_m)) return "wheel radius must be > 0";
  switch (spec.kind) {
    case TerrainKind::kFlat:
      if (!std::isfinite(spec.flat_slope_rad)) return "flat slope must be finite";
      if (std::fabs(spec.flat_slope_rad) > spec.alpha_max_rad) {
        return slope_message(spec.flat_slope_rad, spec.alpha_max_rad, "every x (flat ramp)");
      }
      return "";
    case TerrainKind::kHarmonic:
      return check_harmonic(spec, wheel_radius_m);
    case TerrainKind::kPiecewise:
      return check_piecewise(spec, wheel_radius_m);
  }
  return "unknown terrain kind";
}

}  // namespace

std::string terrain_violation(const TerrainSpec& spec, double wheel_radius_m) {
  // A ground is checked where it is loaded and again where a plant is built on it (several
  // runs of one sweep case): the last answer per thread is kept, as the harmonic scan of
  // [-100, 100] m costs as much as 15 s of simulation.
  struct Checked {
    bool valid = false;
    TerrainSpec spec;
    double wheel_radius_m = 0.0;
    std::string violation;
  };
  thread_local Checked last;
  if (last.valid && same_bits(last.wheel_radius_m, wheel_radius_m) && same_ground(last.spec, spec))
    return last.violation;
  last.violation = check_terrain(spec, wheel_radius_m);
  last.spec = spec;
  last.wheel_radius_m = wheel_radius_m;
  last.valid = true;
  return last.violation;
}

}  // namespace twip::sim
