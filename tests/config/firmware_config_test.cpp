// FirmwareConfig and its parameter table: the defaults are the paper's robot and run as the
// board did before the table existed, every field reads back what was set, a bad value is
// refused with its reason and changes nothing, and the whole-config check names the field.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <string>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/firmware_config.hpp"
#include "firmware/config/param_table.hpp"

using twip::config::FieldType;
using twip::config::FirmwareConfig;
using twip::config::ParamField;
using twip::config::SetResult;

namespace {
const ParamField& field(const char* name) {
  const ParamField* f = twip::config::find_field(name);
  REQUIRE_MESSAGE(f != nullptr, name);
  return *f;
}
}  // namespace

TEST_CASE("GIVEN the default config WHEN validated and derived THEN it is the board's former configuration") {
  const FirmwareConfig c;
  CHECK(twip::config::validate(c) == nullptr);
  const float dt = twip::ControlLoop::kDefaultDt;
  const twip::app::FirmwareAppParams p = twip::config::firmware_app_params(c, dt);
  CHECK(p.validate() == nullptr);
  // What platform/stm32f4's board_app_params() wrote by hand before the table.
  const twip::ControlLoop::Params want = twip::ControlLoop::Params::for_robot(twip::RobotParams{}, dt);
  CHECK(p.loop.controllers.lqr.gain == want.controllers.lqr.gain);
  CHECK(p.loop.controllers.smc.c1 == want.controllers.smc.c1);
  CHECK(p.loop.controllers.smc.c2 == want.controllers.smc.c2);
  CHECK(p.loop.controllers.smc.c3 == want.controllers.smc.c3);
  CHECK(p.loop.controllers.smc.rho == want.controllers.smc.rho);
  CHECK(p.loop.controllers.smc_epe.smc.rho == want.controllers.smc_epe.smc.rho);
  CHECK(p.loop.allocator.max_torque_nm == 19.0f);
  CHECK(p.loop.odometry.counts_per_rev == 8192);
  CHECK(p.motors.heartbeat_timeout_s == 0.3f);
  CHECK(p.telemetry.period_s == 0.01f);
  CHECK(p.drive.controller == twip::ControllerKind::kSmcEpe);
  // AND the config's defaults are the components' own
  CHECK(c.heartbeat_timeout_s == twip::app::CanSimpleMotorsParams{}.heartbeat_timeout_s);
  CHECK(c.telemetry_period_s == twip::app::CanTelemetryParams{}.period_s);
}

TEST_CASE("GIVEN the default config derived for 1 kHz and for 500 Hz THEN every component has that tick and the same seconds") {
  const FirmwareConfig c;
  for (const float dt : {twip::ControlLoop::kDefaultDt, 0.002f}) {
    CAPTURE(dt);
    const twip::app::FirmwareAppParams p = twip::config::firmware_app_params(c, dt);
    CHECK(p.validate() == nullptr);
    CHECK(p.loop.dt_s == dt);
    CHECK(p.motors.dt_s == dt);
    CHECK(p.telemetry.dt_s == dt);
    CHECK(p.motors.heartbeat_timeout_s == c.heartbeat_timeout_s);
    CHECK(p.telemetry.period_s == c.telemetry_period_s);
    CHECK(p.loop.slope.window_s == 0.02f);
    CHECK(p.loop.supervisor.disarm_hold_s == c.disarm_hold_s);
    // AND the one robot the loop's components are built on is the config's
    CHECK(p.loop.robot.m_b == c.robot.m_b);
  }
  // AND a drivers' or telemetry tick that is not the loop's is named
  twip::app::FirmwareAppParams p = twip::config::firmware_app_params(c, twip::ControlLoop::kDefaultDt);
  p.motors.dt_s = 0.002f;
  CHECK(std::string(p.validate()) == "motors");
  p = twip::config::firmware_app_params(c, twip::ControlLoop::kDefaultDt);
  p.telemetry.dt_s = 0.002f;
  CHECK(std::string(p.validate()) == "telemetry");
  CHECK(p.config_error_code() == 9);
}

TEST_CASE("GIVEN the table WHEN walked THEN names are unique, every default is in range and reads back") {
  const FirmwareConfig defaults;
  std::set<std::string> names;
  for (const ParamField& f : twip::config::param_fields()) {
    INFO(f.name);
    CHECK(names.insert(f.name).second);
    CHECK(std::string(f.unit).size() > 0);
    CHECK(std::string(f.meaning).size() > 0);
    CHECK(twip::config::check_field(f, f.get(defaults)) == SetResult::kOk);
    CHECK(twip::config::field_index(f.name) == static_cast<int>(names.size()) - 1);
    // Writing a value inside the range reads back exactly.
    FirmwareConfig c;
    const float v = f.type == FieldType::kSign ? -f.get(defaults) : f.type == FieldType::kReal ? (f.min + f.max) * 0.5f : f.max;
    CHECK(twip::config::set_field(c, f, v) == SetResult::kOk);
    CHECK(f.get(c) == v);
  }
  CHECK(twip::config::table_schema() != 0);
}

TEST_CASE("GIVEN a field WHEN given a bad value THEN it is refused with the reason and the config is unchanged") {
  FirmwareConfig c;
  const FirmwareConfig before;
  CHECK(twip::config::set_field(c, field("robot.m_b"), 0.5f) == SetResult::kOutOfRange);
  CHECK(twip::config::set_field(c, field("robot.m_b"), NAN) == SetResult::kNotFinite);
  CHECK(twip::config::set_field(c, field("motor.left.encoder_cpr"), 100.5f) == SetResult::kNotInteger);
  CHECK(twip::config::set_field(c, field("motor.right.direction"), 0.0f) == SetResult::kNotASign);
  CHECK(twip::config::set_field(c, field("controller.kind"), 7.0f) == SetResult::kOutOfRange);
  for (const ParamField& f : twip::config::param_fields()) CHECK(f.get(c) == f.get(before));
}

TEST_CASE("GIVEN the controller choice WHEN named THEN names and values map both ways") {
  const ParamField& kind = field("controller.kind");
  std::string_view name;
  REQUIRE(twip::config::choice_name(kind, 2.0f, name));
  CHECK(name == "smc-epe");
  float v = -1.0f;
  REQUIRE(twip::config::choice_value(kind, "lqr", v));
  CHECK(v == 0.0f);
  CHECK_FALSE(twip::config::choice_value(kind, "pid", v));
  CHECK_FALSE(twip::config::choice_name(kind, 9.0f, name));
}

TEST_CASE("GIVEN a config each field in range WHEN the whole does not hold together THEN validate names the field") {
  SUBCASE("a surface singular near upright for this robot") {
    FirmwareConfig c;
    c.gains.surface.c2 = 1.0f;  // below (m11 + m12) / (m22 + m12) of the paper's robot
    CHECK(std::string(twip::config::validate(c)) == "gains.c2");
  }
  SUBCASE("an LQR set that does not stabilise") {
    FirmwareConfig c;
    c.gains.lqr = {-10.0f, 0.0f, 0.0f, 0.0f};
    CHECK(std::string(twip::config::validate(c)) == "gains.lqr");
  }
  SUBCASE("a switching gain whose torque alone exceeds both motors") {
    FirmwareConfig c;
    const float per_rho = twip::config::switching_torque_per_rho(c);
    CHECK(c.gains.smc_rho * per_rho < 2.0f * c.torque_limit_nm);  // the paper's rho fits
    c.gains.smc_rho = 1.01f * 2.0f * c.torque_limit_nm / per_rho;
    CHECK(std::string(twip::config::validate(c)) == "gains.smc_rho");
    c.gains.smc_rho = 10.0f;
    c.torque_limit_nm = 0.5f * c.gains.smc_epe_rho * per_rho * 0.99f;  // smc's rho 10 then fails first
    CHECK(std::string(twip::config::validate(c)) == "gains.smc_rho");
  }
  SUBCASE("both drivers on one node id") {
    FirmwareConfig c;
    c.motor[1].node_id = c.motor[0].node_id;
    CHECK(std::string(twip::config::validate(c)) == "motor.right.node_id");
  }
  SUBCASE("wheels that count differently") {
    FirmwareConfig c;
    c.motor[1].gear_ratio = 2.0f;
    CHECK(std::string(twip::config::validate(c)) == "motor.right.gear_ratio");
  }
  SUBCASE("an arming tilt beyond the tilt limit") {
    FirmwareConfig c;
    c.balance_entry_rad = 1.0f;
    CHECK(std::string(twip::config::validate(c)) == "supervisor.balance_entry");
  }
  SUBCASE("a heavier body with the surface designed for it") {
    FirmwareConfig c;
    c.robot.m_b *= 1.2f;
    c.gains = twip::config::derived_gains_keeping_lqr(c);
    CHECK(twip::config::validate(c) == nullptr);
    CHECK(twip::config::firmware_app_params(c, twip::ControlLoop::kDefaultDt).validate() == nullptr);
  }
}
