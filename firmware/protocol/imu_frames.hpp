#pragma once
// IMU sample on the bus as the sensor delivers it: raw int16 per axis at the LSBs of
// firmware/loop/sensor_scaling.hpp, so the receiver gets the same float as an in-process
// reader. Two 8-byte frames (gyro 0x100, accel 0x101), little-endian:
//   bytes 0-1 x, 2-3 y, 4-5 z (int16 raw), 6-7 sequence (uint16, same in both frames).

#include <array>
#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip::protocol {

struct ImuRaw {
  std::array<int16_t, 3> gyro{};   // body-frame rate, kGyroLsbRadps per count
  std::array<int16_t, 3> accel{};  // body-frame specific force, kAccelLsbMps2 per count
  uint16_t sequence = 0;           // increments per sample; pairs the gyro and accel frames
};

// One of the two frames: three axes and the sequence number.
struct ImuAxes {
  std::array<int16_t, 3> raw{};
  uint16_t sequence = 0;
};

hal::CanFrame encode_imu_gyro(const ImuRaw& sample);
hal::CanFrame encode_imu_accel(const ImuRaw& sample);
Decoded<ImuAxes> decode_imu_gyro(const hal::CanFrame& frame);
Decoded<ImuAxes> decode_imu_accel(const hal::CanFrame& frame);

// SI values exactly as gyro_from_raw / accel_from_raw give them; fresh = true.
ImuSample imu_sample_from_raw(const ImuRaw& sample);

}  // namespace twip::protocol
