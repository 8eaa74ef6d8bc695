twip_add_test(supervisor_tests LABEL unit SOURCES supervisor_test.cpp runaway_monitor_test.cpp LIBS twip_firmware)
