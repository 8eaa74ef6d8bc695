#include <cmath>
#include <numbers>
#include <string>

#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_sections.hpp"

namespace twip::sim {

namespace {

// A term's or corner's key is an array element ("terrain.terms[3].wavelength"); its range is
// the envelope's "terrain.<name>".
double within_terrain(const TomlFields& f, std::string_view name, double value) {
  const PhysicalRange& range = physical_range("terrain." + std::string(name));
  if (!within(range, value)) f.fail(name, range_message(range));
  return value;
}

HarmonicTerm read_term(const std::string& file, const toml::node& node, const std::string& path) {
  const auto* t = node.as_table();
  if (!t) fail_at(file, &node, path, "expected a table { kind, amplitude, wavelength, phase }");
  TomlFields f(file, path, *t);
  HarmonicTerm term;
  const std::string kind = f.string("kind");
  if (kind != "cos" && kind != "sin") f.fail("kind", "must be \"cos\" or \"sin\", got \"" + kind + "\"");
  term.is_sin = kind == "sin";
  term.amplitude_m = within_terrain(f, "amplitude", f.number("amplitude", Bound::kFinite));
  term.wavelength_m = within_terrain(f, "wavelength", f.number("wavelength", Bound::kPositive));
  term.phase_rad = f.optional_number("phase", Bound::kFinite).value_or(0.0);
  f.reject_unknown("kind, amplitude, wavelength, phase");
  return term;
}

std::pair<double, double> read_point(const std::string& file, const toml::node& node, const std::string& path) {
  const auto* a = node.as_array();
  if (!a || a->size() != 2) fail_at(file, &node, path, "expected a corner [x, z] of two numbers");
  const PhysicalRange& range = physical_range("terrain.corner");
  const std::pair<double, double> p{number_value(file, *a->get(0), path, Bound::kFinite),
                                    number_value(file, *a->get(1), path, Bound::kFinite)};
  if (!within(range, p.first) || !within(range, p.second)) fail_at(file, &node, path, range_message(range));
  return p;
}

}  // namespace

TerrainSpec read_terrain(TomlFields& f) {
  TerrainSpec spec;
  const std::string kind = f.string("kind");
  if (const auto alpha_max = f.optional_number("alpha_max", Bound::kPositive)) {
    if (*alpha_max >= std::numbers::pi / 2) f.fail("alpha_max", "must be below pi/2");
    spec.alpha_max_rad = *alpha_max;
  }
  if (kind == "flat") {
    spec.kind = TerrainKind::kFlat;
    spec.flat_slope_rad = f.optional_number("slope", Bound::kFinite).value_or(0.0);
    f.reject_unknown("kind, slope, alpha_max");
  } else if (kind == "harmonic") {
    spec.kind = TerrainKind::kHarmonic;
    spec.a0_m = within_terrain(f, "a0", f.optional_number("a0", Bound::kFinite).value_or(0.0));
    const toml::array& terms = f.array("terms");
    if (terms.empty()) f.fail("terms", "needs at least one term");
    within_terrain(f, "terms", static_cast<double>(terms.size()));
    for (std::size_t i = 0; i < terms.size(); ++i)
      spec.terms.push_back(read_term(f.file(), *terms.get(i), f.key_path("terms") + "[" + std::to_string(i) + "]"));
    f.reject_unknown("kind, a0, terms, alpha_max");
  } else if (kind == "piecewise") {
    spec.kind = TerrainKind::kPiecewise;
    const toml::array& points = f.array("points");
    if (points.size() < 2) f.fail("points", "needs at least two corners");
    within_terrain(f, "points", static_cast<double>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string path = f.key_path("points") + "[" + std::to_string(i) + "]";
      spec.points.push_back(read_point(f.file(), *points.get(i), path));
      if (i > 0 && !(spec.points[i].first > spec.points[i - 1].first))
        fail_at(f.file(), points.get(i), path, "corner x must increase strictly");
    }
    f.reject_unknown("kind, points, alpha_max");
  } else {
    f.fail("kind", "must be \"flat\", \"harmonic\" or \"piecewise\", got \"" + kind + "\"");
  }
  return spec;
}

}  // namespace twip::sim
