#pragma once
// The bus's identifier map (11-bit ids; lower id wins arbitration):
//   0x000-0x07F  ODrive CANSimple motor nodes 0..3 (id = node_id << 5 | cmd_id); the
//                default map uses node 1 (left, 0x020-0x03F) and node 2 (right, 0x040-0x05F)
//                and leaves 0x000 free (CANopen NMT, which ODrive reserves).
//   0x000        CANopen NMT from the lockstep time master (Stop all nodes: end of run)
//   0x080        SYNC, as in CANopen: the lockstep time master's tick
//   0x090        operator drive command (speed, yaw rate, request, counter, CRC): an
//                e-stop wins arbitration over everything but the time master
//   0x100-0x101  IMU sample (gyro, accel)
//   0x110-0x112  firmware telemetry (state, torque, timing)
//   0x113-0x117  full-resolution trace (lockstep host-in-the-loop only)
//   0x120-0x121  operator status (arm state, heading, yaw rate, config; link rejections)
//   0x130-0x131  parameter protocol: request (host -> firmware), response (param_frames.hpp);
//                below the telemetry in priority: a parameter session never delays it
// Motor node ids above 3 would reach 0x080 and are rejected by MotorParams::validate().
// firmware/protocol/twip.dbc describes the same map; a test keeps them equal.

#include <cstdint>

namespace twip::protocol {

inline constexpr uint8_t kMaxMotorNodeId = 3;
inline constexpr uint8_t kLeftMotorNodeId = 1;
inline constexpr uint8_t kRightMotorNodeId = 2;

inline constexpr uint32_t kNmtId = 0x000;
inline constexpr uint32_t kSyncId = 0x080;
inline constexpr uint32_t kDriveCommandId = 0x090;
inline constexpr uint32_t kImuGyroId = 0x100;
inline constexpr uint32_t kImuAccelId = 0x101;
inline constexpr uint32_t kTelemetryStateId = 0x110;
inline constexpr uint32_t kTelemetryTorqueId = 0x111;
inline constexpr uint32_t kTelemetryTimingId = 0x112;
inline constexpr uint32_t kTraceReferenceId = 0x113;
inline constexpr uint32_t kTraceEstimateId = 0x114;
inline constexpr uint32_t kTraceCommandId = 0x115;
inline constexpr uint32_t kTracePositionId = 0x116;
inline constexpr uint32_t kTraceYawId = 0x117;
inline constexpr uint32_t kTelemetryStatusId = 0x120;
inline constexpr uint32_t kTelemetryLinkId = 0x121;
inline constexpr uint32_t kParamRequestId = 0x130;
inline constexpr uint32_t kParamResponseId = 0x131;

}  // namespace twip::protocol
