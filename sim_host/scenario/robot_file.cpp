#include "sim_host/scenario/robot_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/control/sliding_surface.hpp"
#include "sim_host/scenario/controller_choice.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_sections.hpp"
#include "sim_host/scenario/toml_fields.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

namespace twip::sim {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string_view section_of(const config::ParamField& f) {
  const std::string_view name(f.name);
  return name.substr(0, name.rfind('.'));
}

std::string_view key_of(const config::ParamField& f) {
  const std::string_view name(f.name);
  return name.substr(name.rfind('.') + 1);
}

std::string range_text(const config::ParamField& f) {
  return "must be within [" + number(f.min) + ", " + number(f.max) + "] " + f.unit + " (" + f.meaning + ")";
}

// The value of `key` as the field's type wants it, or a ScenarioError.
float field_value(TomlFields& t, std::string_view key, const config::ParamField& f) {
  using config::FieldType;
  if (f.type == FieldType::kChoice) {
    const std::string name = t.string(key);
    float v = 0.0f;
    // controller.kind also takes a deprecated name (its note on stderr, once).
    if (std::string_view(f.name) == "controller.kind")
      if (const auto kind = firmware_controller_from_name(name)) return static_cast<float>(*kind);
    if (!config::choice_value(f, name, v))
      t.fail(key, "unknown value '" + name + "' (expected one of " + std::string(f.choices) + ")");
    return v;
  }
  if (f.type == FieldType::kReal) {
    const double v = t.number(key, Bound::kFinite);
    if (!(v >= f.min && v <= f.max)) t.fail(key, number(v) + ": " + range_text(f));
    return static_cast<float>(v);
  }
  const int64_t v = t.integer(key, static_cast<int64_t>(f.min), static_cast<int64_t>(f.max));
  return static_cast<float>(v);
}

// The surface's numbers to four digits, as the sliding-surface design reports them.
std::string digits4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string surface_rejection(const char* field, const RobotParams& robot, const Smc::Params& smc) {
  const SurfaceCheck k = check_surface(robot, smc.surface());
  const std::string f(field);
  if (f == "c2" && !(smc.c2 > k.c2_singular))
    return "gains.c2 = " + digits4(smc.c2) + ": must exceed (m11 + m12) / (m22 + m12) = " + digits4(k.c2_singular) +
           " of this robot (else c g-hat changes sign at upright and the zero dynamics are unstable)";
  if (f == "c2")
    return "gains.c2 = " + digits4(smc.c2) + ": c g-hat is singular at " + digits4(k.singular_tilt_rad * 57.29578) +
           " deg of tilt, inside min_singular_tilt " + digits4(smc.min_singular_tilt_rad * 57.29578) + " deg";
  if (f == "c1")
    return "gains.c1 = " + digits4(smc.c1) + ": must exceed " + digits4(k.c1_min) +
           " for this robot (else the zero dynamics are unstable)";
  return "gains." + f + " is rejected for this robot";
}

}  // namespace

int read_config_section(TomlFields& t, std::string_view section, config::FirmwareConfig& c, bool required,
                        std::string_view extra_keys) {
  int read = 0;
  std::string hint;
  for (const config::ParamField& f : config::param_fields()) {
    if (section_of(f) != section) continue;
    const std::string_view key = key_of(f);
    if (!hint.empty()) hint += ", ";
    hint += key;
    if (!required && t.node(key) == nullptr) continue;  // the default stays
    const float v = field_value(t, key, f);
    const config::SetResult r = config::set_field(c, f, v);
    if (r != config::SetResult::kOk) t.fail(key, number(v) + ": " + config::to_string(r) + ", " + range_text(f));
    ++read;
  }
  if (!extra_keys.empty()) hint += ", " + std::string(extra_keys);
  t.reject_unknown(hint);
  return read;
}

config::FirmwareConfig with_derived_gains(config::FirmwareConfig c, bool lqr_given, bool surface_given,
                                          const std::string& file) {
  if (!surface_given) c.gains.surface = surface_for_robot(c.robot);
  if (!lqr_given) {
    try {
      c.gains.lqr = lqr::balance_gain_for(c.robot);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(file + ": [robot]: no LQR design for this robot (" + e.what() + ")");
    }
  }
  return c;
}

std::string config_rejection(const config::FirmwareConfig& c) {
  const char* bad = config::validate(c);
  if (bad == nullptr) return "";
  const std::string field(bad);
  const app::FirmwareAppParams p = config::firmware_app_params(c, ControlLoop::kDefaultDt);
  if (field == "gains.c1" || field == "gains.c2" || field == "gains.c3") {
    const Smc::Params& smc = p.loop.controllers.smc;
    const char* f = smc.validate(c.robot);
    return surface_rejection(f != nullptr ? f : bad + 6, c.robot, smc);
  }
  if (field == "gains.smc_rho" || field == "gains.smc_epe_rho") {
    const float rho = field == "gains.smc_rho" ? c.gains.smc_rho : c.gains.smc_epe_rho;
    return field + " = " + number(rho) + ": its switching torque rho / |c g-hat| = " +
           number(rho * config::switching_torque_per_rho(c)) + " N m exceeds the planar budget 2 x motor.torque_limit = " +
           number(2.0f * c.torque_limit_nm) + " N m";
  }
  if (field == "gains.lqr") return "gains.lqr_k1..lqr_k4 do not stabilise this robot at upright";
  if (field == "motor.left.gear_ratio")
    return "motor.left: gear_ratio x encoder_cpr = " + number(protocol::wheel_counts_per_rev(c.motor[0])) +
           " counts per wheel turn must be a whole number in [64, 16777216]";
  if (field == "motor.right.gear_ratio") return "motor.right: must count a wheel turn as motor.left does";
  if (field == "motor.right.node_id") return "motor.right.node_id: both drivers on node " + number(c.motor[0].node_id);
  if (field == "supervisor.balance_entry") return "supervisor.balance_entry must be below supervisor.tilt_limit";
  return field + " is rejected (" + bad + ")";
}

RobotFile parse_robot_file(std::string_view text, const std::string& file) {
  const toml::table doc = parse_toml(text, file);
  RobotFile out;
  out.path = file;
  config::FirmwareConfig& c = out.config;
  TomlFields root(file, "", doc);
  {
    TomlFields robot(file, "robot", root.table("robot"));
    read_config_section(robot, "robot", c, true);
    TomlFields exact(file, "robot", root.table("robot"));
    read_robot(exact, out.robot);  // the same keys, kept in double for the plant
  }
  TomlFields motor(file, "motor", root.table("motor"));
  {
    TomlFields left(file, "motor.left", motor.table("left"));
    read_config_section(left, "motor.left", c, true);
    TomlFields right(file, "motor.right", motor.table("right"));
    read_config_section(right, "motor.right", c, true);
  }
  read_config_section(motor, "motor", c, false, "left, right");
  for (const char* section : {"telemetry", "imu", "supervisor", "controller"}) {
    if (const toml::table* t = root.optional_table(section)) {
      TomlFields f(file, section, *t);
      read_config_section(f, section, c, false);
    }
  }
  if (const toml::table* t = root.optional_table("gains")) {
    TomlFields gains(file, "gains", *t);
    const bool any_lqr = gains.node("lqr_k1") || gains.node("lqr_k2") || gains.node("lqr_k3") || gains.node("lqr_k4");
    const bool any_surface = gains.node("c1") || gains.node("c2") || gains.node("c3");
    read_config_section(gains, "gains", c, false);
    // A set is given whole or derived whole: half of a CARE design is no design.
    if (any_lqr && !(gains.node("lqr_k1") && gains.node("lqr_k2") && gains.node("lqr_k3") && gains.node("lqr_k4")))
      gains.fail("lqr_k1", "give all of lqr_k1..lqr_k4, or none (derived by CARE)");
    if (any_surface && !(gains.node("c1") && gains.node("c2") && gains.node("c3")))
      gains.fail("c1", "give all of c1, c2, c3, or none (designed for the robot)");
    out.lqr_given = any_lqr;
    out.surface_given = any_surface;
  }
  root.reject_unknown("robot, motor, telemetry, imu, supervisor, controller, gains");
  try {
    c = with_derived_gains(c, out.lqr_given, out.surface_given, file);
  } catch (const ScenarioError& e) {
    // No CARE design for this robot: the error names the file's [robot] table and its line.
    std::string why = e.what();
    const std::string prefix = file + ": [robot]: ";
    if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
    fail_at(file, doc.get("robot"), "robot", why);
  }
  if (const char* bad = config::validate(c)) {
    // The line of the field the firmware refuses, else of its table (derived gains have none).
    const std::string field = std::string_view(bad) == "gains.lqr" ? "gains.lqr_k1" : bad;
    const toml::node* at = doc.at_path(field).node();
    if (at == nullptr) at = doc.at_path(field.substr(0, field.rfind('.'))).node();
    fail_at(file, at, field, config_rejection(c));
  }
  return out;
}

RobotFile load_robot_file(const std::string& path) {
  return parse_robot_file(read_input_file(path, "robot"), path);
}

}  // namespace twip::sim
