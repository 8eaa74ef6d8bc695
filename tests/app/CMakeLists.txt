twip_add_test(app_operator_link_test LABEL unit SOURCES operator_link_test.cpp LIBS twip_firmware)
twip_add_test(app_can_telemetry_test LABEL unit SOURCES can_telemetry_test.cpp LIBS twip_firmware)
if(TARGET twip_platform_linux)
  twip_add_test(app_firmware_app_test LABEL unit SOURCES firmware_app_test.cpp emulated_odrive_test.cpp
                fault_detection_test.cpp
                LIBS twip_firmware twip_sim twip_platform_linux)
endif()
