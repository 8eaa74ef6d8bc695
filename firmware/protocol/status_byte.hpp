#pragma once
// The mode, fault and flag bytes that the telemetry and trace frames share, and the
// checks a decoder makes on them.

#include <cstdint>

#include "hal/types/control_output.hpp"

namespace twip::protocol {

inline constexpr uint8_t kMaxModeByte = static_cast<uint8_t>(Mode::kFault);
inline constexpr uint8_t kMaxFaultByte = static_cast<uint8_t>(FaultCode::kRunaway);
inline constexpr uint8_t kFlagEnable = 1u << 0;     // the drivers are enabled
inline constexpr uint8_t kFlagSaturated = 1u << 1;  // a motor torque was clipped
inline constexpr uint8_t kTraceFlagTrackingHold = 1u << 2;  // Trace_Command only: the controlled stop

constexpr uint8_t flags_byte(bool enable, bool saturated) {
  return static_cast<uint8_t>((enable ? kFlagEnable : 0u) | (saturated ? kFlagSaturated : 0u));
}
constexpr bool valid_mode_byte(uint8_t b) { return b <= kMaxModeByte; }
constexpr bool valid_fault_byte(uint8_t b) { return b <= kMaxFaultByte; }
constexpr bool valid_flags_byte(uint8_t b) { return (b & ~(kFlagEnable | kFlagSaturated)) == 0; }

}  // namespace twip::protocol
