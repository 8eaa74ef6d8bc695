#pragma once
// Bosch BMI088 IMU on SPI (datasheet BST-BMI088-DS001): two dies with their own chip
// selects. What is not a bus transfer lives here, host-testable: the register map, the
// bring-up sequence as a table of steps, and parsing of burst reads into an ImuSample in
// the body frame at the resolution of firmware/loop/sensor_scaling.hpp.

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip::stm32f4::bmi088 {

enum class Die : uint8_t { kAccel, kGyro };

inline constexpr uint8_t kReadBit = 0x80;
inline constexpr uint8_t kSoftResetValue = 0xB6;

namespace acc {  // accelerometer registers (datasheet 5.3)
inline constexpr uint8_t kChipId = 0x00, kChipIdValue = 0x1E;
inline constexpr uint8_t kDataX = 0x12;  // X/Y/Z LSB,MSB: 6 bytes
inline constexpr uint8_t kConf = 0x40, kConfNormal1600Hz = 0xAC;  // bwp normal, ODR 1600 Hz
inline constexpr uint8_t kRange = 0x41, kRange6g = 0x01;          // +-6 g = kAccelLsbMps2
inline constexpr uint8_t kPwrConf = 0x7C, kPwrConfActive = 0x00;
inline constexpr uint8_t kPwrCtrl = 0x7D, kPwrCtrlOn = 0x04;
inline constexpr uint8_t kSoftReset = 0x7E;
}  // namespace acc

namespace gyr {  // gyroscope registers (datasheet 5.5)
inline constexpr uint8_t kChipId = 0x00, kChipIdValue = 0x0F;
inline constexpr uint8_t kDataX = 0x02;  // X/Y/Z LSB,MSB: 6 bytes
inline constexpr uint8_t kRange = 0x0F, kRange2000dps = 0x00;  // = kGyroLsbRadps
inline constexpr uint8_t kBandwidth = 0x10, kOdr2000Bw230 = 0x01;  // a new sample every 1 kHz tick
inline constexpr uint8_t kSoftReset = 0x14;
}  // namespace gyr

// One step of the bring-up. kRead steps of an id register must return `value`.
struct InitStep {
  enum class Op : uint8_t { kWrite, kRead, kCheckId, kDelay } op;
  Die die;
  uint8_t reg;
  uint8_t value;
  uint32_t delay_us;  // wait after the step
};

// The accelerometer starts in I2C mode: a rising edge on its chip select (the dummy read)
// switches it to SPI, and a soft reset sends it back, so the dummy read follows each reset.
// Soft reset takes 1 ms (accel) and 30 ms (gyro). The accel powers up in suspend; register
// writes there need >= 450 us between them, and the datasheet asks 450 us after power-on;
// 5 ms (Bosch's own driver's figure) is used after each power step, boot time is cheap.
inline constexpr std::array<InitStep, 13> kInitSequence{{
    {InitStep::Op::kDelay, Die::kAccel, 0, 0, 1000},  // power-on to first access
    {InitStep::Op::kRead, Die::kAccel, acc::kChipId, 0, 100},  // dummy read: I2C -> SPI
    {InitStep::Op::kWrite, Die::kAccel, acc::kSoftReset, kSoftResetValue, 1000},
    {InitStep::Op::kRead, Die::kAccel, acc::kChipId, 0, 100},  // dummy read again after reset
    {InitStep::Op::kCheckId, Die::kAccel, acc::kChipId, acc::kChipIdValue, 0},
    {InitStep::Op::kWrite, Die::kAccel, acc::kPwrConf, acc::kPwrConfActive, 5000},
    {InitStep::Op::kWrite, Die::kAccel, acc::kPwrCtrl, acc::kPwrCtrlOn, 5000},
    {InitStep::Op::kWrite, Die::kAccel, acc::kRange, acc::kRange6g, 1000},
    {InitStep::Op::kWrite, Die::kAccel, acc::kConf, acc::kConfNormal1600Hz, 1000},
    {InitStep::Op::kWrite, Die::kGyro, gyr::kSoftReset, kSoftResetValue, 30000},
    {InitStep::Op::kCheckId, Die::kGyro, gyr::kChipId, gyr::kChipIdValue, 0},
    {InitStep::Op::kWrite, Die::kGyro, gyr::kRange, gyr::kRange2000dps, 1000},
    {InitStep::Op::kWrite, Die::kGyro, gyr::kBandwidth, gyr::kOdr2000Bw230, 1000},
}};

// Bytes clocked for a read of n registers: address, then (accel only) one dummy byte.
constexpr size_t read_length(Die die, size_t n) { return 1 + (die == Die::kAccel ? 1 : 0) + n; }
constexpr size_t payload_offset(Die die) { return die == Die::kAccel ? 2 : 1; }

inline constexpr size_t kAccelBurst = read_length(Die::kAccel, 6);  // 8 bytes
inline constexpr size_t kGyroBurst = read_length(Die::kGyro, 6);    // 7 bytes

// How the sensor sits in the body: body axis i reads sign[i] * sensor axis axis[i].
struct MountingParams {
  std::array<uint8_t, 3> axis{0, 1, 2};  // sensor axis (0 x, 1 y, 2 z) for body x, y, z
  std::array<int8_t, 3> sign{1, 1, 1};   // +1 or -1 per body axis

  const char* validate() const;
};

// Raw little-endian int16 triple at the payload of a burst read.
std::array<int16_t, 3> parse_triple(const uint8_t* payload);

// Scales and rotates the raw triples into the body frame. A negated -32768 saturates to
// +32767 so that every value stays an int16 multiple of the LSB.
ImuSample to_body_sample(const std::array<int16_t, 3>& gyro_raw,
                         const std::array<int16_t, 3>& accel_raw, const MountingParams& m);

}  // namespace twip::stm32f4::bmi088
