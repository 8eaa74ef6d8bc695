target_sources(twip_firmware PRIVATE
  attitude_estimator.cpp
  equilibrium_point_estimator.cpp
  heading_estimator.cpp
  imu_calibration.cpp
  rate_differentiator.cpp
  slope_ekf.cpp
  traction_hold.cpp
  wheel_odometry.cpp)
