#include "firmware/app/can_imu.hpp"

#include "firmware/protocol/can_id_map.hpp"

namespace twip::app {

bool CanImu::accept(const hal::CanFrame& frame) {
  if (frame.extended || (frame.id != protocol::kImuGyroId && frame.id != protocol::kImuAccelId)) return false;
  const bool gyro = frame.id == protocol::kImuGyroId;
  const auto axes = gyro ? protocol::decode_imu_gyro(frame) : protocol::decode_imu_accel(frame);
  if (!axes.ok()) {
    ++malformed_frames_;
    return true;
  }
  take(axes.value, gyro);
  return true;
}

void CanImu::take(const protocol::ImuAxes& axes, bool gyro) {
  // A half of another sample than the one pending starts a new pair.
  if ((have_gyro_ || have_accel_) && axes.sequence != pending_.sequence) {
    ++unpaired_frames_;
    have_gyro_ = false;
    have_accel_ = false;
  }
  pending_.sequence = axes.sequence;
  if (gyro) {
    pending_.gyro = axes.raw;
    have_gyro_ = true;
  } else {
    pending_.accel = axes.raw;
    have_accel_ = true;
  }
  if (have_gyro_ && have_accel_) {
    have_gyro_ = false;
    have_accel_ = false;
    // A sample not newer than the last one (a duplicate, or one overtaken on the bus) is
    // never used again: the sequence is 16 bits, so "newer" is within half its range.
    if (have_sequence_ && static_cast<int16_t>(pending_.sequence - latest_sequence_) <= 0) {
      ++old_samples_;
      return;
    }
    have_sequence_ = true;
    latest_sequence_ = pending_.sequence;
    latest_ = protocol::imu_sample_from_raw(pending_);
    fresh_ = true;
  }
}

ImuSample CanImu::read() {
  ImuSample s = latest_;
  s.fresh = fresh_;
  fresh_ = false;
  return s;
}

void CanImu::reset() { *this = CanImu{}; }

}  // namespace twip::app
