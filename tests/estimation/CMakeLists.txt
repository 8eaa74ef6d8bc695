twip_add_test(estimation_tests LABEL unit
  SOURCES attitude_estimator_test.cpp equilibrium_point_estimator_test.cpp imu_calibration_test.cpp
          rate_differentiator_test.cpp slope_ekf_test.cpp wheel_odometry_test.cpp
          heading_estimator_test.cpp traction_hold_test.cpp
  LIBS twip_firmware)
