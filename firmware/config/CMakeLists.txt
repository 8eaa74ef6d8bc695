# Configuration: FirmwareConfig and its parameter table (every settable field once), and the
# two-copy flash parameter store that keeps it across power cycles.
target_sources(twip_firmware PRIVATE firmware_config.cpp param_table.cpp param_store.cpp param_server.cpp)
