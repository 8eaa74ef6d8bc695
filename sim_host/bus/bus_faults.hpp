#pragma once
// Faults the plant's bus node injects, drawn from its own seeded generator so that a run
// with faults is as reproducible as one without (platform/linux/README.md, lockstep).
// Two kinds of description: BusFaults, probabilities that hold for a whole run (twip-plant
// flags), and ScheduledFault, a scenario's [[fault]] entries, each a kind acting from a time
// for a duration (README "Faults"). The node is the same in process (twip-sim) and in
// lockstep (twip-plant), so both runs see the same frames.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace twip::sim {

struct BusFaults {
  double sensor_loss = 0.0;         // fraction 0..1 of sensor frames (encoder, IMU) not sent
  double torque_loss = 0.0;         // fraction 0..1 of received Set_Input_Torque frames ignored
                                    // (the driver holds its previous input, as an ODrive does)
  uint32_t latency_ticks = 0;       // sensor frames go out this many ticks late
  bool heartbeat_error = false;     // the left driver reports an axis error and drops to idle
  bool heartbeat_missing = false;   // the left driver stops sending heartbeats
  uint32_t garbage_every_ticks = 0; // every N ticks: a malformed frame, an unknown id (and, on
                                    // UDP, a garbage datagram from the caller); 0 = never

  const char* validate() const;     // nullptr, or the bad field
  bool any() const {
    return sensor_loss > 0.0 || torque_loss > 0.0 || latency_ticks > 0 || heartbeat_error ||
           heartbeat_missing || garbage_every_ticks > 0;
  }
};

enum class FaultKind : uint8_t {
  kImuLoss,      // IMU frames lost (each with probability `loss`)
  kImuStuck,     // the IMU repeats the last sample it sent before the fault
  kImuJump,      // the IMU's values jump by `gyro` (pitch rate, rad/s) and `accel` (x, m/s^2)
  kEncoderJump,  // a wheel's driver position jumps by `counts` motor counts, and back after
  kEncoderWrap,  // a wheel's driver count starts `counts` from the int32 limit (counts > 0: below
                 // +2^31, wraps counting up; < 0: above -2^31, wraps counting down)
  kDriverReset,  // a wheel's driver reboots: silent for the duration, then idle, position 0
  kTorqueLoss,   // Set_Input_Torque frames ignored (each with probability `loss`; input held)
  kBusOff,       // the plant side's controller is bus-off: nothing it sends goes out, nothing
                 // sent to it arrives (the drivers hold their input); SYNC and trace still run
  kSyncPause,    // no SYNC: the lockstep firmware does not tick; the drivers hold their input
  kDuplicate,    // every frame the plant side sends (SYNC included) goes out twice
  kReorder,      // the sensor frames of every other tick are held and sent after the next tick's
  kBabble,       // a babbling node sends `frames` frames with id `id` every tick
};
inline constexpr const char* kFaultKindNames =
    "imu_loss, imu_stuck, imu_jump, encoder_jump, encoder_wrap, driver_reset, torque_loss, bus_off, sync_pause, "
    "duplicate, reorder, babble";
const char* fault_kind_name(FaultKind kind);
std::optional<FaultKind> fault_kind_from_name(std::string_view name);

// One [[fault]] entry. Times count from the release (the first tick the firmware reports
// BALANCE), so an arming delay does not move a fault out of the run; the node rounds them
// to whole ticks (a fault of duration D acts on round(D / tick) ticks).
struct ScheduledFault {
  FaultKind kind = FaultKind::kImuLoss;
  double time_s = 0.0;      // s after release when the fault starts
  double duration_s = 0.0;  // s it lasts (encoder_wrap: 0, it acts from power-up)
  int wheel = -1;           // 0 left, 1 right, -1 both (encoder and driver kinds: one wheel)
  double loss = 1.0;        // imu_loss, torque_loss: fraction 0..1 of the frames lost
  double gyro_radps = 0.0;  // imu_jump: added to the pitch rate (gyro y)
  double accel_mps2 = 0.0;  // imu_jump: added to the forward specific force (accel x)
  int32_t counts = 0;       // encoder_jump: motor counts added; encoder_wrap: counts from the limit
  uint32_t frames = 0;      // babble: frames per tick
  uint32_t id = 0;          // babble: the babbler's 11-bit id
};
using FaultSchedule = std::vector<ScheduledFault>;

// Uniform doubles in [0, 1) from a splitmix64 stream: the same sequence on every platform.
class FaultDice {
 public:
  explicit FaultDice(uint64_t seed) : state_(seed) {}
  double roll();
  uint64_t next();  // the raw 64-bit draw

 private:
  uint64_t state_;
};

}  // namespace twip::sim
