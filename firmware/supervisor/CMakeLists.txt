target_sources(twip_firmware PRIVATE supervisor.cpp runaway_monitor.cpp)
