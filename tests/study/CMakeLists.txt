twip_add_test(sil_tests LABEL unit SOURCES motor_drivers_test.cpp firmware_in_the_loop_test.cpp steering_test.cpp
  LIBS twip_sim)
twip_add_test(study_tests LABEL integration SOURCES study_test.cpp LIBS twip_sim_cli TIMEOUT 600)
