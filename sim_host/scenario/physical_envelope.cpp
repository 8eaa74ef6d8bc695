#include "sim_host/scenario/physical_envelope.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "firmware/config/param_table.hpp"

#include "firmware/control/reference_generator.hpp"
#include "firmware/supervisor/supervisor.hpp"
#include "sim_host/plant/terrain.hpp"

namespace twip::sim {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

// The robot's ranges and the motor torque limit are the parameter table's
// (firmware/config/param_table.cpp): the firmware and every file share them. The rest: wide
// enough for every case a sweep draws, narrow enough that a units mistake is caught.
constexpr std::array kEnvelope{
    PhysicalRange{"motor.lag", 0.0, 0.1, "s", "a torque loop slower than 100 control ticks is not a torque source"},
    PhysicalRange{"motor.coulomb", 0.0, 50.0, "N m", "dry friction of a geared motor at most"},
    PhysicalRange{"motor.coulomb_width", 1e-4, 100.0, "rad/s", "the smoothing of the friction's sign"},
    PhysicalRange{"sensors.noise", 0.1, 100.0, "x", "0.1 to 100 x a BMI088's noise; below 0.1 the quantised samples repeat exactly, which the firmware takes for a stuck IMU"},
    PhysicalRange{"sensors.gyro_bias", -1.0, 1.0, "rad/s", "per axis; a BMI088 is within 0.0175"},
    PhysicalRange{"sensors.accel_bias", -10.0, 10.0, "m/s^2", "per axis; a BMI088 is within 0.2"},
    PhysicalRange{"sensors.mount", -3.0, 3.0, "m", "the IMU on the body, within its length"},
    PhysicalRange{"sensors.misalignment", -0.5, 0.5, "rad", "an IMU mounted within 29 deg of the body's axes"},
    PhysicalRange{"sensors.latency", 0.0, 50.0, "ticks", "an IMU sample older than 50 ms is not a balance sensor"},
    PhysicalRange{"sensors.counts_per_rev", 64.0, 16777216.0, "counts", "an encoder coarser than 5.6 deg per count cannot measure a wheel's rate"},
    PhysicalRange{"initial.x", -1e4, 1e4, "m", "on the ground (harmonic ground is validated on [-100, 100] m)"},
    PhysicalRange{"initial.theta_b", -kHalfPi, kHalfPi, "rad", "upright; with a controller, within the supervisor's balance entry tilt"},
    PhysicalRange{"initial.dtheta_b", -10.0, 10.0, "rad/s", "a release, not a throw"},
    PhysicalRange{"initial.speed", -10.0, 10.0, "m/s", "a release, not a throw"},
    PhysicalRange{"reference.speed", -1.0, 1.0, "m/s", "the firmware's speed limit (ReferenceGenerator max_speed_mps)"},
    PhysicalRange{"reference.position", -1e4, 1e4, "m", "on the ground"},
    PhysicalRange{"run.duration", 0.001, 1e6, "s", "at least one control tick, at most about 11 days"},
    PhysicalRange{"terrain.terms", 1.0, kHarmonicMaxTerms, "terms", "each term costs every plant step and the validation grid"},
    PhysicalRange{"terrain.wavelength", kHarmonicMinWavelength_m, 1e5, "m", "shorter is surface texture the rigid-wheel contact does not model; bounds the validation grid"},
    PhysicalRange{"terrain.amplitude", -100.0, 100.0, "m", "a hill, not a cliff"},
    PhysicalRange{"terrain.a0", -1e3, 1e3, "m", "the ground's height offset"},
    PhysicalRange{"terrain.points", 2.0, 10000.0, "corners", "each corner is an event the plant locates"},
    PhysicalRange{"terrain.corner", -1e4, 1e4, "m", "corner x and z on a 20 km course"},
};

std::string format_value(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Checker {
  EnvelopeViolation found;
  bool clean() const { return found.ok(); }
  void fail(std::string_view key, double v, const std::string& why) {
    if (clean()) found = {std::string(key), format_value(v) + ": " + why};
  }
  void check(std::string_view key, double v) {
    const PhysicalRange& r = physical_range(key);
    if (!within(r, v)) fail(key, v, range_message(r));
  }
};

// A float bound as the decimal it was written as (1e-3f is 1.00000005e-3 in double).
double decimal(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", static_cast<double>(v));
  return std::strtod(buf, nullptr);
}

// The parameter table's rows a scenario also sets: [robot] and [motor] torque_limit.
const std::vector<PhysicalRange>& table_ranges() {
  static const std::vector<PhysicalRange> ranges = [] {
    std::vector<PhysicalRange> out;
    for (const config::ParamField& f : config::param_fields()) {
      const std::string_view name(f.name);
      if (name.starts_with("robot.") || name == "motor.torque_limit")
        out.push_back(PhysicalRange{f.name, decimal(f.min), decimal(f.max), f.unit, f.meaning});
    }
    return out;
  }();
  return ranges;
}

}  // namespace

std::vector<PhysicalRange> physical_envelope() {
  std::vector<PhysicalRange> all = table_ranges();
  all.insert(all.end(), kEnvelope.begin(), kEnvelope.end());
  return all;
}

const PhysicalRange& physical_range(std::string_view key) {
  for (const PhysicalRange& r : table_ranges())
    if (key == r.key) return r;
  for (const PhysicalRange& r : kEnvelope)
    if (key == r.key) return r;
  throw std::logic_error("physical envelope: no range for '" + std::string(key) + "'");
}

bool within(const PhysicalRange& range, double value) { return value >= range.lo && value <= range.hi; }

std::string range_message(const PhysicalRange& range) {
  return "must be within [" + format_value(range.lo) + ", " + format_value(range.hi) + "] " + range.unit + " (" +
         range.why + ")";
}

EnvelopeViolation envelope_violation(const Scenario& s) {
  Checker c;
  const PlantRobotParams& robot = s.plant.robot;
  c.check("robot.m_w", robot.m_w);
  c.check("robot.m_b", robot.m_b);
  c.check("robot.I_b", robot.I_b);
  c.check("robot.I_w", robot.I_w);
  c.check("robot.r", robot.r);
  c.check("robot.l_c", robot.l_c);
  c.check("robot.g", robot.g);
  c.check("robot.c_w", robot.c_w);
  c.check("robot.track", robot.track_m);
  c.check("robot.I_bz", robot.I_bz);
  const PlantRobotParams& believed = s.firmware_robot;
  c.check("robot.m_w", believed.m_w);
  c.check("robot.m_b", believed.m_b);
  c.check("robot.I_b", believed.I_b);
  c.check("robot.I_w", believed.I_w);
  c.check("robot.r", believed.r);
  c.check("robot.l_c", believed.l_c);
  c.check("robot.g", believed.g);
  c.check("robot.c_w", believed.c_w);
  c.check("robot.track", believed.track_m);
  c.check("robot.I_bz", believed.I_bz);
  const MotorParams& m = s.plant.motor;
  c.check("motor.torque_limit", m.torque_limit_nm);
  c.check("motor.lag", m.lag_tau_s);
  c.check("motor.coulomb", m.coulomb_nm);
  c.check("motor.coulomb_width", m.coulomb_width_radps);
  for (double b : s.sensors.imu.gyro_bias_radps) c.check("sensors.gyro_bias", b);
  for (double b : s.sensors.imu.accel_bias_mps2) c.check("sensors.accel_bias", b);
  c.check("sensors.mount", s.sensors.imu.mount_along_m);
  c.check("sensors.mount", s.sensors.imu.mount_forward_m);
  c.check("sensors.misalignment", s.sensors.imu.misalignment_rad);
  c.check("sensors.latency", s.sensors.imu.latency_ticks);
  c.check("sensors.counts_per_rev", s.sensors.wheel.counts_per_rev);
  c.check("initial.x", s.initial.x_m);
  c.check("initial.theta_b", s.initial.theta_b_rad);
  c.check("initial.dtheta_b", s.initial.dtheta_b_radps);
  c.check("initial.speed", s.initial.speed_mps);
  c.check("reference.speed", s.reference.speed_mps);
  const double max_speed = ReferenceGenerator::Params{}.max_speed_mps;
  if (!(std::fabs(s.reference.speed_mps) <= max_speed))
    c.fail("reference.speed", s.reference.speed_mps,
           "beyond the firmware's limit of " + format_value(max_speed) + " m/s (ReferenceGenerator max_speed_mps)");
  if (s.reference.position_m) c.check("reference.position", *s.reference.position_m);
  c.check("run.duration", s.run.duration_s);
  if (!(s.run.duration_s >= s.plant.tick_s))
    c.fail("run.duration", s.run.duration_s, "shorter than one control tick (" + format_value(s.plant.tick_s) + " s)");
  const double entry = Supervisor::Params{}.balance_entry_rad;
  if (s.controller != kNoController && !(std::fabs(s.initial.theta_b_rad) <= entry))
    c.fail("initial.theta_b", s.initial.theta_b_rad,
           "with a controller, must be within +-" + format_value(entry) +
               " rad (the supervisor's balance entry tilt: the firmware would never release the robot)");
  const TerrainSpec& t = s.plant.terrain;
  if (t.kind == TerrainKind::kHarmonic) {
    c.check("terrain.terms", static_cast<double>(t.terms.size()));
    for (const HarmonicTerm& term : t.terms) {
      c.check("terrain.wavelength", term.wavelength_m);
      c.check("terrain.amplitude", term.amplitude_m);
    }
    c.check("terrain.a0", t.a0_m);
    if (!(std::fabs(s.initial.x_m) <= kHarmonicCheckMax_m))
      c.fail("initial.x", s.initial.x_m, "harmonic ground is validated on [-100, 100] m only");
  } else if (t.kind == TerrainKind::kPiecewise) {
    c.check("terrain.points", static_cast<double>(t.points.size()));
    for (const auto& [x, z] : t.points) {
      c.check("terrain.corner", x);
      c.check("terrain.corner", z);
    }
  }
  return c.found;
}

}  // namespace twip::sim
