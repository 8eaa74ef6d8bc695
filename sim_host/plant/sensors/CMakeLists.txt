# The sensor models (their Params are part of a scenario and validated with it).
target_sources(twip_scenario PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/gaussian_noise.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wheel_encoder_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_suite.cpp
)
