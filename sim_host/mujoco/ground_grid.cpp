#include "sim_host/mujoco/ground_grid.hpp"

#include <algorithm>
#include <cmath>

#include "sim_host/plant/terrain.hpp"

namespace twip::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

double profile_height(const TerrainSpec& t, double x) {
  switch (t.kind) {
    case TerrainKind::kFlat:
      return x * std::tan(t.flat_slope_rad);
    case TerrainKind::kHarmonic:
      return HarmonicGround(t).at(x).z_m;
    case TerrainKind::kPiecewise: {
      // The first and last segments extend to infinity (plant/README.md).
      const auto& pts = t.points;
      std::size_t i = 1;
      while (i + 1 < pts.size() && x > pts[i].first) ++i;
      const auto& [xa, za] = pts[i - 1];
      const auto& [xb, zb] = pts[i];
      return za + (zb - za) * (x - xa) / (xb - xa);
    }
  }
  return 0.0;
}

double bump(const MujocoParams& p, double track_m, double x, double y) {
  // Under the left wheel only: the left half of the ground beyond a quarter track.
  if (p.bump_height_m <= 0.0 || y < 0.25 * track_m) return 0.0;
  const double u = (x - p.bump_x_m) / p.bump_length_m;
  if (std::fabs(u) >= 0.5) return 0.0;
  return 0.5 * p.bump_height_m * (1.0 + std::cos(2.0 * kPi * u));
}

}  // namespace

double ground_height(const TerrainSpec& terrain, const MujocoParams& p, double track_m, double x_m, double y_m) {
  return profile_height(terrain, x_m) + y_m * std::tan(p.cross_slope_rad) + bump(p, track_m, x_m, y_m);
}

GroundGrid ground_grid(const TerrainSpec& terrain, const MujocoParams& p, double track_m, double start_x_m) {
  GroundGrid g;
  if (terrain.kind == TerrainKind::kFlat && p.bump_height_m <= 0.0) {
    g.slope_rad = terrain.flat_slope_rad;
    g.cross_slope_rad = p.cross_slope_rad;
    return g;
  }
  double lo = start_x_m - p.ground_margin_m;
  double hi = start_x_m + p.ground_reach_m + p.ground_margin_m;
  if (terrain.kind == TerrainKind::kPiecewise && !terrain.points.empty()) {
    lo = std::min(lo, terrain.points.front().first - p.ground_margin_m);
    hi = std::max(hi, terrain.points.back().first + p.ground_margin_m);
  }
  g.plane = false;
  g.ncol = static_cast<int>(std::ceil((hi - lo) / p.grid_dx_m)) + 1;
  g.x0_m = lo;
  g.dx_m = p.grid_dx_m;
  // Each strip is most of a half track wide: the wheel can wander sideways that far.
  g.half_width_m = 0.45 * track_m;
  // Across a strip the profile is extruded: 2 rows hold it; a bump needs grid_dy_m.
  g.nrow = p.bump_height_m > 0.0 ? static_cast<int>(std::ceil(2.0 * g.half_width_m / p.grid_dy_m)) + 1 : 2;
  const std::size_t ncol = static_cast<std::size_t>(g.ncol);
  for (std::size_t w = 0; w < 2; ++w) {
    GroundStrip& strip = g.strips[w];
    strip.y_m = (w == 0 ? 0.5 : -0.5) * track_m;
    strip.z_m.resize(static_cast<std::size_t>(g.nrow) * ncol);
    for (int r = 0; r < g.nrow; ++r) {
      const double y = strip.y_m - g.half_width_m + 2.0 * g.half_width_m * r / (g.nrow - 1);
      for (std::size_t c = 0; c < ncol; ++c)
        strip.z_m[static_cast<std::size_t>(r) * ncol + c] =
            ground_height(terrain, p, track_m, lo + static_cast<double>(c) * g.dx_m, y);
    }
  }
  return g;
}

}  // namespace twip::sim
