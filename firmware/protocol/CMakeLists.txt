# CAN protocol codecs: ODrive CANSimple, the project's IMU/telemetry/SYNC frames, SLCAN lines
# (CAN frames over a serial byte stream), and the motor-space <-> wheel-space mapping.
# twip.dbc describes the same frames.
target_sources(twip_firmware PRIVATE
  decode_result.cpp
  drive_command.cpp
  imu_frames.cpp
  motor_mapping.cpp
  nmt_frame.cpp
  odrive_cansimple.cpp
  param_frames.cpp
  slcan_codec.cpp
  sync_frame.cpp
  telemetry_frames.cpp
  trace_frames.cpp)
