twip_add_test(bus_tests LABEL unit SOURCES in_process_bus_test.cpp timeline_player_test.cpp LIBS twip_sim)
