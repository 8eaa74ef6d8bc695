#include "sim_host/sweep/sweep_spec.hpp"

#include <cmath>
#include <numbers>

#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

namespace {

// [lo, hi] with lo <= hi, both within [min, max].
Range read_range(TomlFields& f, std::string_view key, double min, double max) {
  const toml::array& a = f.array(key);
  if (a.size() != 2) f.fail(key, "expected a range [lo, hi] of two numbers");
  Range r{number_value(f.file(), *a.get(0), f.key_path(key), Bound::kFinite),
          number_value(f.file(), *a.get(1), f.key_path(key), Bound::kFinite)};
  if (r.lo > r.hi) f.fail(key, "lo must not exceed hi");
  if (r.lo < min || r.hi > max)
    f.fail(key, "must lie within [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return r;
}

std::optional<Range> optional_range(TomlFields& f, std::string_view key, double min, double max) {
  if (!f.optional_array(key)) return std::nullopt;
  return read_range(f, key, min, max);
}

void read_sweep(TomlFields& f, SweepSpec& s) {
  s.cases = static_cast<int>(f.integer("cases", 1, 100000));
  s.seed = static_cast<uint64_t>(f.integer("seed", 0, std::numeric_limits<int64_t>::max()));
  s.duration_s = f.number("duration", Bound::kPositive);
  if (s.duration_s > 3600.0) f.fail("duration", "must be at most 3600 s");
  s.theta_b_rad = f.optional_number("theta_b", Bound::kFinite).value_or(0.0);
  if (std::fabs(s.theta_b_rad) >= 0.5) f.fail("theta_b", "must be within (-0.5, 0.5) rad");
  s.controllers = all_controller_kinds();
  if (const toml::array* a = f.optional_array("controllers")) {
    if (a->empty()) f.fail("controllers", "needs at least one controller");
    s.controllers.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto* name = a->get(i)->as_string();
      const auto c = name ? firmware_controller_from_name(name->get()) : std::nullopt;
      if (!c)
        fail_at(f.file(), a->get(i), f.key_path("controllers"), "expected one of " + std::string(kControllerKindNames));
      s.controllers.push_back(*c);
    }
  }
  s.oracle_slope = f.optional_bool("oracle_slope").value_or(false);
  f.reject_unknown("cases, seed, duration, theta_b, controllers, oracle_slope");
}

void read_ground(TomlFields& f, SweepSpec& s) {
  const toml::array& kinds = f.array("kinds");
  if (kinds.empty()) f.fail("kinds", "needs \"harmonic\", \"piecewise\" or both");
  s.harmonic = s.piecewise = false;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const auto* k = kinds.get(i)->as_string();
    if (k && k->get() == "harmonic") {
      s.harmonic = true;
    } else if (k && k->get() == "piecewise") {
      s.piecewise = true;
    } else {
      fail_at(f.file(), kinds.get(i), f.key_path("kinds"), "expected \"harmonic\" or \"piecewise\"");
    }
  }
  if (const auto a = f.optional_number("alpha_max", Bound::kPositive)) {
    if (*a >= std::numbers::pi / 2) f.fail("alpha_max", "must be below pi/2");
    s.alpha_max_rad = *a;
  }
  if (const toml::table* t = f.optional_table("harmonic")) {
    TomlFields h(f.file(), f.key_path("harmonic"), *t);
    if (h.optional_array("terms")) {
      const Range n = read_range(h, "terms", 1, 8);
      if (n.lo != std::floor(n.lo) || n.hi != std::floor(n.hi)) h.fail("terms", "must be whole numbers");
      s.terms_min = static_cast<int>(n.lo);
      s.terms_max = static_cast<int>(n.hi);
    }
    if (const auto r = optional_range(h, "amplitude", 0.0, 10.0)) s.amplitude = *r;
    if (const auto r = optional_range(h, "wavelength", 0.2, 1000.0)) s.wavelength = *r;
    h.reject_unknown("terms, amplitude, wavelength");
  }
  if (const toml::table* t = f.optional_table("piecewise")) {
    TomlFields p(f.file(), f.key_path("piecewise"), *t);
    if (const auto r = optional_range(p, "segment_length", 0.3, 1000.0)) s.segment_length = *r;
    if (const auto r = optional_range(p, "slope", -1.5, 1.5)) s.slope = *r;
    p.reject_unknown("segment_length, slope");
  }
  f.reject_unknown("kinds, alpha_max, harmonic, piecewise");
}

void read_perturbations(TomlFields& f, SweepSpec& s) {
  struct Limits {
    Perturbation first;
    int axes;
    double min, max;
  };
  constexpr double kBig = 1e6;
  const Limits limits[] = {
      {Perturbation::kMb, 1, 0.05, 20.0},          {Perturbation::kLc, 1, 0.05, 20.0},
      {Perturbation::kIb, 1, 0.05, 20.0},          {Perturbation::kCw, 1, 0.0, 100.0},
      {Perturbation::kR, 1, 0.5, 2.0},             {Perturbation::kPayloadMass, 1, 0.0, 1000.0},
      {Perturbation::kPayloadHeight, 1, -10.0, 10.0}, {Perturbation::kGyroBiasX, 3, -10.0, 10.0},
      {Perturbation::kAccelBiasX, 3, -50.0, 50.0}, {Perturbation::kMisalignment, 1, -0.49, 0.49},
      {Perturbation::kNoise, 1, 0.0, 1000.0},      {Perturbation::kLatency, 1, 0.0, 1000.0},
      {Perturbation::kMotorLag, 1, 0.0, 10.0},     {Perturbation::kCoulomb, 1, 0.0, kBig},
      {Perturbation::kTorqueLimit, 1, 0.01, kBig}, {Perturbation::kSpeed, 1, -1.0, 1.0},
  };
  std::string keys;
  for (const Limits& l : limits) {
    const char* key = info(l.first).key;
    keys += (keys.empty() ? "" : ", ") + std::string(key);
    const auto r = optional_range(f, key, l.min, l.max);
    if (!r) continue;
    if (info(l.first).integer && (r->lo != std::floor(r->lo) || r->hi != std::floor(r->hi)))
      f.fail(key, "must be whole numbers");
    for (int a = 0; a < l.axes; ++a) s.ranges[static_cast<std::size_t>(l.first) + static_cast<std::size_t>(a)] = r;
  }
  f.reject_unknown(keys);
}

void read_faults(TomlFields& f, SweepSpec& s) {
  CampaignSpec c;
  c.seed = s.seed;
  c.max_faults = static_cast<int>(f.optional_integer("max_faults", 1, 10).value_or(c.max_faults));
  c.window_s = f.optional_number("window", Bound::kPositive).value_or(c.window_s);
  if (!(c.window_s < s.duration_s)) f.fail("window", "must be shorter than [sweep] duration");
  c.max_duration_s = f.optional_number("max_duration", Bound::kPositive).value_or(c.max_duration_s);
  if (!(c.max_duration_s >= 0.001 && c.max_duration_s <= 1.0)) f.fail("max_duration", "must be within [0.001, 1] s");
  f.reject_unknown("max_faults, window, max_duration");
  s.faults = c;
}

}  // namespace

SweepSpec parse_sweep_spec(std::string_view text, const std::string& file) {
  const toml::table doc = parse_toml(text, file);
  SweepSpec s;
  s.path = file;
  TomlFields root(file, "", doc);
  TomlFields sweep(file, "sweep", root.table("sweep"));
  read_sweep(sweep, s);
  TomlFields ground(file, "ground", root.table("ground"));
  read_ground(ground, s);
  if (const toml::table* t = root.optional_table("perturbations")) {
    TomlFields p(file, "perturbations", *t);
    read_perturbations(p, s);
  }
  if (const toml::table* t = root.optional_table("faults")) {
    TomlFields faults(file, "faults", *t);
    read_faults(faults, s);
  }
  root.reject_unknown("sweep, ground, perturbations, faults");
  return s;
}

SweepSpec load_sweep_spec(const std::string& path) {
  return parse_sweep_spec(read_input_file(path, "sweep"), path);
}

}  // namespace twip::sim
