twip_add_test(control_model_tests LABEL unit
  SOURCES twip_model_test.cpp
  LIBS twip_firmware)
twip_add_test(control_lqr_design_tests LABEL unit
  SOURCES lqr_design_test.cpp
  LIBS twip_lqr_design twip_firmware)
twip_add_test(control_tests LABEL unit
  SOURCES smc_test.cpp sliding_surface_test.cpp lqr_test.cpp reference_generator_test.cpp torque_allocator_test.cpp
          closed_loop_test.cpp yaw_rate_controller_test.cpp
  LIBS twip_firmware)
twip_add_test(control_lqr_epe_tests LABEL unit
  SOURCES lqr_epe_test.cpp wheel_disturbance_observer_test.cpp wheel_slip_detector_test.cpp lean_trim_test.cpp
          lean_lead_test.cpp lean_scale_fit_test.cpp speed_ring_test.cpp
  LIBS twip_firmware)
