# The firmware app over the HAL: the CANSimple wheel drivers (shared with the board port),
# the IMU and telemetry on the bus, and the one loop that ties them to ControlLoop.
target_sources(twip_firmware PRIVATE
  can_imu.cpp
  cansimple_motors.cpp
  encoder_monitor.cpp
  imu_plausibility.cpp
  firmware_app.cpp
  operator_link.cpp)
