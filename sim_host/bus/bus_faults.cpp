#include "sim_host/bus/bus_faults.hpp"

#include <cmath>

namespace twip::sim {

namespace {
struct KindName {
  FaultKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {FaultKind::kImuLoss, "imu_loss"},         {FaultKind::kImuStuck, "imu_stuck"},
    {FaultKind::kImuJump, "imu_jump"},         {FaultKind::kEncoderJump, "encoder_jump"},
    {FaultKind::kEncoderWrap, "encoder_wrap"}, {FaultKind::kDriverReset, "driver_reset"},
    {FaultKind::kTorqueLoss, "torque_loss"},   {FaultKind::kBusOff, "bus_off"},
    {FaultKind::kSyncPause, "sync_pause"},     {FaultKind::kDuplicate, "duplicate"},
    {FaultKind::kReorder, "reorder"},          {FaultKind::kBabble, "babble"},
};
}  // namespace

const char* fault_kind_name(FaultKind kind) {
  for (const KindName& k : kKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

std::optional<FaultKind> fault_kind_from_name(std::string_view name) {
  for (const KindName& k : kKinds)
    if (name == k.name) return k.kind;
  return std::nullopt;
}

const char* BusFaults::validate() const {
  if (!(sensor_loss >= 0.0 && sensor_loss <= 1.0)) return "sensor_loss";
  if (!(torque_loss >= 0.0 && torque_loss <= 1.0)) return "torque_loss";
  if (latency_ticks > 1000) return "latency_ticks";
  return nullptr;
}

uint64_t FaultDice::next() {
  // splitmix64 (Steele, Lea, Flood 2014): fixed, portable, good enough for fault draws.
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double FaultDice::roll() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

}  // namespace twip::sim
