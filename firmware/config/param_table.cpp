#include "firmware/config/param_table.hpp"

#include <array>
#include <cmath>
#include <type_traits>

namespace twip::config {

namespace {

template <typename T>
constexpr float to_float(T v) {
  if constexpr (std::is_enum_v<T>) return static_cast<float>(static_cast<std::underlying_type_t<T>>(v));
  else return static_cast<float>(v);
}

template <typename T>
constexpr T from_float(float v) {
  if constexpr (std::is_enum_v<T>) return static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
  else return static_cast<T>(v);
}

// One table row per field: `member` is the field's place in FirmwareConfig, written once.
#define TWIP_FIELD(NAME, TYPE, UNIT, MIN, MAX, CHOICES, MEANING, MEMBER)                                   \
  ParamField {                                                                                             \
    NAME, UNIT, TYPE, MIN, MAX, MEANING, CHOICES, [](const FirmwareConfig& c) { return to_float(c.MEMBER); }, \
        [](FirmwareConfig& c, float v) { c.MEMBER = from_float<std::remove_cvref_t<decltype(c.MEMBER)>>(v); }                  \
  }
#define TWIP_REAL(NAME, UNIT, MIN, MAX, MEANING, MEMBER) \
  TWIP_FIELD(NAME, FieldType::kReal, UNIT, MIN, MAX, {}, MEANING, MEMBER)
#define TWIP_MOTOR(SIDE, I)                                                                                       \
  TWIP_FIELD("motor." SIDE ".node_id", FieldType::kInteger, "-", 0.0f, static_cast<float>(protocol::kMaxMotorNodeId), \
             {}, "CANSimple node id of the " SIDE " wheel's driver", motor[I].node_id),                       \
      TWIP_FIELD("motor." SIDE ".direction", FieldType::kSign, "-", -1.0f, 1.0f, {},                          \
                 "+1: positive motor rotation drives the " SIDE " wheel forward; -1: mirrored", motor[I].direction), \
      TWIP_REAL("motor." SIDE ".gear_ratio", "-", 0.01f, 1000.0f, "motor turns per " SIDE " wheel turn",          \
                motor[I].gear_ratio),                                                                              \
      TWIP_FIELD("motor." SIDE ".encoder_cpr", FieldType::kInteger, "counts", 16.0f, 16777216.0f, {},        \
                 "encoder counts per motor turn of the " SIDE " driver", motor[I].encoder_cpr)

// The robot's ranges: wide enough for every robot a sweep perturbs (+-40 % of the paper's and a
// payload), narrow enough that a units mistake (mm for m) or a typo in the exponent is caught.
// The element type is spelled out: GCC 12 puts a deduced std::array of these in .data (RAM).
constexpr std::array<ParamField, kParamCount> kFields{
    TWIP_REAL("robot.m_w", "kg", 0.1f, 100.0f, "mass of the two wheels together", robot.m_w),
    TWIP_REAL("robot.m_b", "kg", 1.0f, 1000.0f, "mass of the body", robot.m_b),
    TWIP_REAL("robot.I_b", "kg m^2", 1e-3f, 1000.0f, "body pitch inertia about its centre of mass", robot.I_b),
    TWIP_REAL("robot.I_w", "kg m^2", 0.0f, 100.0f, "inertia of the two wheels about the axle", robot.I_w),
    TWIP_REAL("robot.r", "m", 0.02f, 1.0f, "wheel radius", robot.r),
    TWIP_REAL("robot.l_c", "m", 0.01f, 3.0f, "axle to body centre of mass", robot.l_c),
    TWIP_REAL("robot.g", "m/s^2", 1.0f, 30.0f, "gravity (the paper's constants need 9.8)", robot.g),
    TWIP_REAL("robot.c_w", "N m s/rad", 0.0f, 100.0f, "viscous damping of wheel-vs-body rotation", robot.c_w),
    TWIP_REAL("robot.track", "m", 0.05f, 5.0f, "distance between the wheels' contact points", robot.track_m),
    TWIP_REAL("robot.I_bz", "kg m^2", 1e-3f, 1000.0f, "body yaw inertia about its up axis", robot.I_bz),
    TWIP_MOTOR("left", 0),
    TWIP_MOTOR("right", 1),
    TWIP_REAL("motor.torque_limit", "N m", 0.1f, 500.0f, "wheel torque limit per motor", torque_limit_nm),
    TWIP_REAL("motor.slew", "N m/s", 1.0f, 1e6f, "wheel torque slew limit per motor", torque_slew_nmps),
    // The drivers' firmware: 0.5 (ODrive v3.x) or 0.6 (Pro, S1, Micro); the enum's values are 5, 6.
    ParamField{"motor.odrive", "-", FieldType::kChoice, 0.0f, 1.0f,
               "the drivers' ODrive firmware generation (0.5: v3.x; 0.6: Pro, S1, Micro)", "0.5, 0.6",
               [](const FirmwareConfig& c) { return c.odrive == protocol::odrive::Generation::k05 ? 0.0f : 1.0f; },
               [](FirmwareConfig& c, float v) {
                 c.odrive = v == 0.0f ? protocol::odrive::Generation::k05 : protocol::odrive::Generation::k06;
               }},
    TWIP_REAL("motor.heartbeat_timeout", "s", 0.01f, 10.0f, "a driver without a heartbeat this long is missing",
              heartbeat_timeout_s),
    TWIP_REAL("telemetry.period", "s", 0.001f, 1.0f, "time between status and state telemetry frames",
              telemetry_period_s),
    TWIP_REAL("imu.height", "m", -3.0f, 3.0f, "the IMU up the body axis from the axle", imu_height_m),
    TWIP_REAL("supervisor.balance_entry", "rad", 0.01f, 1.5f, "largest pitch, either way, allowed at arming", balance_entry_rad),
    TWIP_REAL("supervisor.arm_max_pitch_rate", "rad/s", 0.01f, 10.0f, "largest pitch rate allowed at arming",
              arm_max_pitch_rate_radps),
    TWIP_REAL("supervisor.arm_max_speed", "m/s", 0.01f, 10.0f, "largest path speed allowed at arming", arm_max_speed_mps),
    TWIP_REAL("supervisor.tilt_limit", "rad", 0.02f, 1.57f, "pitch, either way, beyond which balancing faults", tilt_limit_rad),
    TWIP_REAL("supervisor.disarm_hold", "s", 0.0f, 3600.0f, "time held at rest after a disarm before torque off",
              disarm_hold_s),
    // The kinds and their names are the controller-kind table's (controller_kinds.hpp).
    TWIP_FIELD("controller.kind", FieldType::kChoice, "-", 0.0f, static_cast<float>(kControllerKinds.size() - 1),
               kControllerKindNames, "the controller the robot balances with", controller),
    TWIP_REAL("gains.lqr_k1", "N m/rad", -1e4f, 1e4f, "state feedback on pitch (lqr, lqr-epe)", gains.lqr[0]),
    TWIP_REAL("gains.lqr_k2", "N m s/rad", -1e4f, 1e4f, "state feedback on pitch rate", gains.lqr[1]),
    TWIP_REAL("gains.lqr_k3", "N m/rad", -1e4f, 1e4f, "state feedback on wheel angle", gains.lqr[2]),
    TWIP_REAL("gains.lqr_k4", "N m s/rad", -1e4f, 1e4f, "state feedback on wheel rate", gains.lqr[3]),
    TWIP_REAL("gains.c1", "1/s", 0.0f, 1000.0f, "sliding surface: pitch-error weight (smc, smc-epe)", gains.surface.c1),
    TWIP_REAL("gains.c2", "-", 0.0f, 1000.0f, "sliding surface: pitch-rate weight", gains.surface.c2),
    TWIP_REAL("gains.c3", "1/s", 0.0f, 1000.0f, "sliding surface: wheel-angle-error weight", gains.surface.c3),
    TWIP_REAL("gains.smc_rho", "rad/s^2", 0.0f, 1000.0f, "smc's switching gain, eq (20)", gains.smc_rho),
    TWIP_REAL("gains.smc_epe_rho", "rad/s^2", 0.0f, 1000.0f, "smc-epe's switching gain", gains.smc_epe_rho),
    TWIP_REAL("gains.phi", "rad/s", 1e-3f, 100.0f, "boundary-layer width of both sliding modes", gains.phi),
};

constexpr bool rows_filled() {
  for (const ParamField& f : kFields)
    if (f.name == nullptr) return false;
  return true;
}
static_assert(rows_filled(), "kParamCount (param_table.hpp) is larger than the table: count its rows");

#undef TWIP_MOTOR
#undef TWIP_REAL
#undef TWIP_FIELD

constexpr bool same(const char* a, std::string_view b) { return std::string_view(a) == b; }

constexpr uint16_t crc16_ccitt(uint16_t crc, std::string_view bytes) {
  for (const char ch : bytes) {
    crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(static_cast<uint8_t>(ch)) << 8));
    for (int i = 0; i < 8; ++i)
      crc = static_cast<uint16_t>((crc & 0x8000u) != 0 ? (crc << 1) ^ 0x1021u : crc << 1);
  }
  return crc;
}

constexpr uint16_t compute_schema() {
  uint16_t crc = 0xFFFF;
  for (const ParamField& f : kFields) {
    crc = crc16_ccitt(crc, f.name);
    const char type[2] = {static_cast<char>('0' + static_cast<int>(f.type)), '\0'};
    crc = crc16_ccitt(crc, std::string_view(type, 1));
  }
  return crc == 0 ? uint16_t{1} : crc;
}

constexpr bool names_unique() {
  for (std::size_t i = 0; i < kFields.size(); ++i)
    for (std::size_t j = i + 1; j < kFields.size(); ++j)
      if (same(kFields[i].name, kFields[j].name)) return false;
  return true;
}
static_assert(names_unique(), "two parameter table rows share a name");

constexpr bool ranges_ordered() {
  for (const ParamField& f : kFields)
    if (!(f.min <= f.max)) return false;
  return true;
}
static_assert(ranges_ordered(), "a parameter table row has min > max");

}  // namespace

std::span<const ParamField> param_fields() { return kFields; }

const ParamField* find_field(std::string_view name) {
  for (const ParamField& f : kFields)
    if (same(f.name, name)) return &f;
  return nullptr;
}

int field_index(std::string_view name) {
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (same(kFields[i].name, name)) return static_cast<int>(i);
  return -1;
}

uint16_t table_schema() {
  static constexpr uint16_t kSchema = compute_schema();
  return kSchema;
}

const char* to_string(SetResult r) {
  switch (r) {
    case SetResult::kOk: return "ok";
    case SetResult::kNotFinite: return "not a finite number";
    case SetResult::kOutOfRange: return "out of range";
    case SetResult::kNotInteger: return "not a whole number";
    case SetResult::kNotASign: return "not -1 or +1";
  }
  return "unknown";
}

SetResult check_field(const ParamField& f, float value) {
  if (!std::isfinite(value)) return SetResult::kNotFinite;
  if (f.type != FieldType::kReal && value != std::nearbyint(value)) return SetResult::kNotInteger;
  if (f.type == FieldType::kSign && value != 1.0f && value != -1.0f) return SetResult::kNotASign;
  if (!(value >= f.min && value <= f.max)) return SetResult::kOutOfRange;
  return SetResult::kOk;
}

SetResult set_field(FirmwareConfig& c, const ParamField& f, float value) {
  const SetResult r = check_field(f, value);
  if (r == SetResult::kOk) f.put(c, value);
  return r;
}

namespace {

// The next name of a ", " list, taken off its front (no substr: nothing here can throw).
std::string_view next_choice(std::string_view& rest) {
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  std::string_view name = rest;
  const std::size_t comma = rest.find(',');
  if (comma == std::string_view::npos) {
    rest = std::string_view{};
  } else {
    name.remove_suffix(name.size() - comma);
    rest.remove_prefix(comma + 1);
  }
  return name;
}

}  // namespace

bool choice_name(const ParamField& f, float value, std::string_view& out) {
  if (f.type != FieldType::kChoice || f.choices.empty() || check_field(f, value) != SetResult::kOk) return false;
  std::string_view rest(f.choices);
  for (int i = 0; !rest.empty(); ++i) {
    const std::string_view name = next_choice(rest);
    if (i == static_cast<int>(value)) {
      out = name;
      return true;
    }
  }
  return false;
}

bool choice_value(const ParamField& f, std::string_view name, float& value) {
  if (f.type != FieldType::kChoice || f.choices.empty()) return false;
  std::string_view rest(f.choices);
  for (int i = 0; !rest.empty(); ++i) {
    if (next_choice(rest) == name) {
      value = static_cast<float>(i);
      return true;
    }
  }
  return false;
}

void to_values(const FirmwareConfig& c, std::span<float, kParamCount> out) {
  for (std::size_t i = 0; i < kParamCount; ++i) out[i] = kFields[i].get(c);
}

int from_values(FirmwareConfig& c, std::span<const float, kParamCount> values) {
  for (std::size_t i = 0; i < kParamCount; ++i)
    if (check_field(kFields[i], values[i]) != SetResult::kOk) return static_cast<int>(i);
  for (std::size_t i = 0; i < kParamCount; ++i) kFields[i].put(c, values[i]);
  return -1;
}

}  // namespace twip::config
