# Configuration the firmware keeps across power cycles: the two-copy parameter store.
target_sources(twip_firmware PRIVATE param_store.cpp)
