#include "sim_host/sweep/sweep_case.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "sim_host/plant/sensors/gaussian_noise.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace twip::sim {

namespace {

constexpr int kMaxGroundDraws = 1000;
constexpr uint64_t kGroundStream = 100;
constexpr uint64_t kSensorStream = 200;

double uniform(Xoshiro256pp& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(Xoshiro256pp& rng, const Range& r) { return r.lo + (r.hi - r.lo) * uniform(rng); }
int uniform_int(Xoshiro256pp& rng, int lo, int hi) {
  return std::min(hi, lo + static_cast<int>(std::floor(uniform(rng) * (hi - lo + 1))));
}

// Shortest round-trip form: the file reads back the very double that was drawn.
std::string num(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string harmonic_ground(const SweepSpec& spec, Xoshiro256pp& rng) {
  std::string t = "kind = \"harmonic\"\na0 = 0.0\nterms = [\n";
  const int n = uniform_int(rng, spec.terms_min, spec.terms_max);
  for (int i = 0; i < n; ++i) {
    const bool is_sin = uniform(rng) < 0.5;
    const double a = uniform(rng, spec.amplitude);
    const double l = uniform(rng, spec.wavelength);
    const double ph = uniform(rng, {0.0, 2.0 * std::numbers::pi});
    t += "  { kind = \"" + std::string(is_sin ? "sin" : "cos") + "\", amplitude = " + num(a) +
         ", wavelength = " + num(l) + ", phase = " + num(ph) + " },\n";
  }
  return t + "]\n";
}

// A level pad [-1, 1] m around the start, random segments out to where the reference takes
// the robot in `duration` (plus 3 m) on either side.
std::string piecewise_ground(const SweepSpec& spec, Xoshiro256pp& rng) {
  const Range speed = spec.ranges[static_cast<std::size_t>(Perturbation::kSpeed)].value_or(
      Range{info(Perturbation::kSpeed).nominal, info(Perturbation::kSpeed).nominal});
  const double right = std::max(0.0, speed.hi) * spec.duration_s + 3.0;
  const double left = std::max(0.0, -speed.lo) * spec.duration_s + 3.0;
  std::vector<std::pair<double, double>> back{{-1.0, 0.0}}, ahead{{1.0, 0.0}};
  auto grow = [&](std::vector<std::pair<double, double>>& pts, double dir, double reach) {
    while (dir * pts.back().first < reach) {
      const double dx = uniform(rng, spec.segment_length);
      const double dz = dx * std::tan(uniform(rng, spec.slope));
      pts.emplace_back(pts.back().first + dir * dx, pts.back().second + dir * dz);
    }
  };
  grow(ahead, 1.0, right);
  grow(back, -1.0, left);
  std::string t = "kind = \"piecewise\"\npoints = [";
  bool first = true;
  auto add = [&](const std::pair<double, double>& p) {
    t += (first ? "" : ", ") + std::string("[") + num(p.first) + ", " + num(p.second) + "]";
    first = false;
  };
  for (auto it = back.rbegin(); it != back.rend(); ++it) add(*it);
  for (const auto& p : ahead) add(p);
  return t + "]\n";
}

std::string value(const PerturbationValues& v, Perturbation p) {
  const double x = v[static_cast<std::size_t>(p)];
  return info(p).integer ? std::to_string(static_cast<long long>(x)) : num(x);
}

std::string case_toml(const SweepSpec& spec, const SweepCase& c, const std::string& ground, uint64_t run_seed,
                      const std::string& case_path) {
  const PerturbationValues& v = c.values;
  const PlantRobotParams nominal{};
  auto at = [&](Perturbation p) { return v[static_cast<std::size_t>(p)]; };
  auto vec3 = [&](Perturbation x) {
    const auto i = static_cast<std::size_t>(x);
    std::string t = "[";
    t += num(v[i]);
    t += ", ";
    t += num(v[i + 1]);
    t += ", ";
    t += num(v[i + 2]);
    return t + "]";
  };
  std::string t;
  t += "# Case " + std::to_string(c.index) + " of the sweep " + spec.path + " (seed " + std::to_string(spec.seed) +
       "), written by twip-sim sweep. Re-run it with\n#   twip-sim run " + case_path +
       " --controller NAME\n# [robot] is the firmware's nominal robot (defaults); [plant_robot] is the world's.\n\n";
  t += "[terrain]\n" + ground + "alpha_max = " + num(spec.alpha_max_rad) + "\n\n";
  t += "[initial]\nx = 0.0\ntheta_b = " + num(spec.theta_b_rad) + "\n\n";
  t += "[reference]\nspeed = " + value(v, Perturbation::kSpeed) + "\n\n";
  t += "[controller]\nkind = \"" + std::string(controller_name(spec.controllers.front())) + "\"\n";
  t += spec.oracle_slope ? "oracle_slope = true\n\n" : "\n";
  t += "[run]\nduration = " + num(spec.duration_s) + "\nseed = " + std::to_string(run_seed) + "\n\n";
  t += "[plant_robot]\nm_b = " + num(nominal.m_b * at(Perturbation::kMb)) +
       "\nl_c = " + num(nominal.l_c * at(Perturbation::kLc)) + "\nI_b = " + num(nominal.I_b * at(Perturbation::kIb)) +
       "\nc_w = " + num(nominal.c_w * at(Perturbation::kCw)) + "\nr = " + num(nominal.r * at(Perturbation::kR)) +
       "\npayload_mass = " + value(v, Perturbation::kPayloadMass) +
       "\npayload_height = " + value(v, Perturbation::kPayloadHeight) + "\n\n";
  t += "[motor]\ntorque_limit = " + value(v, Perturbation::kTorqueLimit) + "\nlag = " +
       value(v, Perturbation::kMotorLag) + "\ncoulomb = " + value(v, Perturbation::kCoulomb) + "\n\n";
  t += "[sensors]\nnoise = " + value(v, Perturbation::kNoise) + "\ngyro_bias = " + vec3(Perturbation::kGyroBiasX) +
       "\naccel_bias = " + vec3(Perturbation::kAccelBiasX) + "\nmisalignment = " +
       value(v, Perturbation::kMisalignment) + "\nlatency = " + value(v, Perturbation::kLatency) + "\n";
  return t;
}

}  // namespace

SweepCase make_sweep_case(const SweepSpec& spec, int index, const std::string& case_path) {
  SweepCase c;
  c.index = index;
  const uint64_t case_seed = derive_seed(spec.seed, static_cast<uint64_t>(index));
  for (std::size_t p = 0; p < kPerturbationCount; ++p) {
    const PerturbationInfo& pi = perturbation_table()[p];
    if (!spec.ranges[p]) {
      c.values[p] = pi.nominal;
      continue;
    }
    Xoshiro256pp rng(derive_seed(case_seed, 1 + p));
    const Range& r = *spec.ranges[p];
    c.values[p] = pi.integer ? uniform_int(rng, static_cast<int>(r.lo), static_cast<int>(r.hi)) : uniform(rng, r);
  }
  // A non-negative int64, as [run] seed must be.
  const uint64_t run_seed = derive_seed(case_seed, kSensorStream) >> 1;
  Xoshiro256pp rng(derive_seed(case_seed, kGroundStream));
  std::string last_error;
  for (c.ground_draws = 1; c.ground_draws <= kMaxGroundDraws; ++c.ground_draws) {
    const bool harmonic = spec.harmonic && (!spec.piecewise || uniform(rng) < 0.5);
    c.ground = harmonic ? "harmonic" : "piecewise";
    c.toml = case_toml(spec, c, harmonic ? harmonic_ground(spec, rng) : piecewise_ground(spec, rng), run_seed,
                       case_path);
    if (spec.faults) c.toml.append(1, '\n').append(fault_schedule_toml(campaign_faults(*spec.faults, index)));
    try {
      c.scenario = parse_scenario(c.toml, case_path);
      return c;
    } catch (const ScenarioError& e) {
      last_error = e.what();
    }
  }
  throw ScenarioError(spec.path + ": key 'ground': case " + std::to_string(index) + " found no ground the loader accepts in " +
                      std::to_string(kMaxGroundDraws) + " draws (last: " + last_error + ")");
}

}  // namespace twip::sim
