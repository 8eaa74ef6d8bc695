// [[fault]] entries of a scenario file (README "Faults"): a kind, a time after release, a
// duration, and the keys of the kind; every other key is an error.

#include <cmath>
#include <limits>
#include <string>

#include "sim_host/scenario/scenario_sections.hpp"

namespace twip::sim {

namespace {

constexpr double kMaxFaultTime_s = 1e6;      // the longest run the loader accepts
constexpr int64_t kMaxJumpCounts = 1 << 30;  // an encoder jump larger than this is a wrap
constexpr int64_t kMaxBabbleFrames = 200;    // the in-process bus holds 256 frames per tick
constexpr int64_t kMaxStandardId = 0x7FF;

int read_wheel(TomlFields& f, bool required) {
  if (!required && f.node("wheel") == nullptr) {
    f.optional_string("wheel");  // marks the key read
    return -1;
  }
  const std::string w = f.string("wheel");
  if (w == "left") return 0;
  if (w == "right") return 1;
  if (w == "both" && !required) return -1;
  f.fail("wheel", "unknown wheel '" + w + (required ? "' (this kind acts on one wheel: expected left or right)"
                                                    : "' (expected left, right or both)"));
}

double read_loss(TomlFields& f) {
  const double loss = f.optional_number("loss", Bound::kPositive).value_or(1.0);
  if (loss > 1.0) f.fail("loss", "must be a fraction in (0, 1]");
  return loss;
}

ScheduledFault read_fault(TomlFields& f) {
  ScheduledFault fault;
  const std::string kind = f.string("kind");
  const auto k = fault_kind_from_name(kind);
  if (!k) f.fail("kind", "unknown fault kind '" + kind + "' (expected one of " + kFaultKindNames + ")");
  fault.kind = *k;
  if (fault.kind == FaultKind::kEncoderWrap) {
    // The count's frame is the driver's since power-up: no time, no duration.
    fault.wheel = read_wheel(f, true);
    fault.counts = static_cast<int32_t>(f.integer("counts", -kMaxJumpCounts, kMaxJumpCounts));
    if (fault.counts == 0) f.fail("counts", "must be nonzero (> 0: below +2^31, < 0: above -2^31)");
    f.reject_unknown("kind, wheel, counts (encoder_wrap acts from power-up: no time or duration)");
    return fault;
  }
  fault.time_s = f.number("time", Bound::kNonNegative);
  if (fault.time_s > kMaxFaultTime_s) f.fail("time", "must be at most 1e6 s");
  fault.duration_s = f.number("duration", Bound::kPositive);
  if (fault.duration_s > kMaxFaultTime_s) f.fail("duration", "must be at most 1e6 s");
  switch (fault.kind) {
    case FaultKind::kImuLoss:
      fault.loss = read_loss(f);
      f.reject_unknown("kind, time, duration, loss");
      break;
    case FaultKind::kImuJump:
      fault.gyro_radps = f.optional_number("gyro", Bound::kFinite).value_or(0.0);
      fault.accel_mps2 = f.optional_number("accel", Bound::kFinite).value_or(0.0);
      if (fault.gyro_radps == 0.0 && fault.accel_mps2 == 0.0) f.fail("kind", "imu_jump needs a nonzero 'gyro' or 'accel'");
      // The BMI088's ranges (sensor_scaling.hpp): a jump beyond them saturates the int16.
      if (std::abs(fault.gyro_radps) > 34.9) f.fail("gyro", "must be within +-34.9 rad/s (the gyro's range)");
      if (std::abs(fault.accel_mps2) > 58.8) f.fail("accel", "must be within +-58.8 m/s^2 (the accelerometer's range)");
      f.reject_unknown("kind, time, duration, gyro, accel");
      break;
    case FaultKind::kEncoderJump:
      fault.wheel = read_wheel(f, true);
      fault.counts = static_cast<int32_t>(f.integer("counts", -kMaxJumpCounts, kMaxJumpCounts));
      if (fault.counts == 0) f.fail("counts", "must be nonzero");
      f.reject_unknown("kind, time, duration, wheel, counts");
      break;
    case FaultKind::kDriverReset:
      fault.wheel = read_wheel(f, true);
      f.reject_unknown("kind, time, duration, wheel");
      break;
    case FaultKind::kTorqueLoss:
      fault.wheel = read_wheel(f, false);
      fault.loss = read_loss(f);
      f.reject_unknown("kind, time, duration, wheel, loss");
      break;
    case FaultKind::kBabble:
      fault.frames = static_cast<uint32_t>(f.optional_integer("frames", 1, kMaxBabbleFrames).value_or(100));
      fault.id = static_cast<uint32_t>(f.optional_integer("id", 0, kMaxStandardId).value_or(0x7F0));
      f.reject_unknown("kind, time, duration, frames, id");
      break;
    case FaultKind::kImuStuck:
    case FaultKind::kBusOff:
    case FaultKind::kSyncPause:
    case FaultKind::kDuplicate:
    case FaultKind::kReorder:
    case FaultKind::kEncoderWrap:
      f.reject_unknown("kind, time, duration");
      break;
  }
  return fault;
}

}  // namespace

FaultSchedule read_fault_schedule(TomlFields& root) {
  FaultSchedule schedule;
  const toml::array* entries = root.optional_array("fault");
  if (entries == nullptr) return schedule;
  if (entries->empty()) root.fail("fault", "must hold at least one entry (or leave it out)");
  for (size_t i = 0; i < entries->size(); ++i) {
    const std::string path = "fault[" + std::to_string(i) + "]";
    const toml::node& n = *entries->get(i);
    const toml::table* table = n.as_table();
    if (table == nullptr) fail_at(root.file(), &n, path, "expected a table ([[fault]] entries)");
    TomlFields f(root.file(), path, *table);
    const ScheduledFault fault = read_fault(f);
    if (fault.kind == FaultKind::kEncoderWrap) {
      for (const ScheduledFault& other : schedule)
        if (other.kind == FaultKind::kEncoderWrap && other.wheel == fault.wheel)
          f.fail("wheel", "this wheel already has an encoder_wrap entry");
    }
    schedule.push_back(fault);
  }
  return schedule;
}

}  // namespace twip::sim
