#pragma once
// The IMU as it arrives on a shared CAN bus (firmware/protocol/imu_frames.hpp): a gyro and
// an accel frame with the same sequence number make one sample. The bus owner hands every
// frame to accept(); read() returns the latest complete sample, fresh only if it completed
// since the previous read. A frame that fails to decode is counted and dropped, and so is a
// sample whose sequence is not newer than the last one used (old_samples). A stuck sensor
// (the same six values again and again) is ImuPlausibility's check, for every IMU.

#include <cstdint>

#include "firmware/protocol/imu_frames.hpp"
#include "hal/can_frame.hpp"
#include "hal/imu.hpp"

namespace twip::app {

class CanImu final : public hal::Imu {
 public:
  // true when the frame is an IMU frame (decoded or malformed), false for any other id.
  bool accept(const hal::CanFrame& frame);
  ImuSample read() override;
  void reset();

  uint32_t malformed_frames() const { return malformed_frames_; }
  uint32_t unpaired_frames() const { return unpaired_frames_; }  // a half replaced before its pair came
  uint32_t old_samples() const { return old_samples_; }          // a complete sample not newer than the last

 private:
  void take(const protocol::ImuAxes& axes, bool gyro);

  protocol::ImuRaw pending_{};
  bool have_gyro_ = false;
  bool have_accel_ = false;
  ImuSample latest_{};
  bool fresh_ = false;
  bool have_sequence_ = false;
  uint16_t latest_sequence_ = 0;
  uint32_t old_samples_ = 0;
  uint32_t malformed_frames_ = 0;
  uint32_t unpaired_frames_ = 0;
};

}  // namespace twip::app
