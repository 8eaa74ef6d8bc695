twip_add_test(config_param_store_test LABEL unit SOURCES param_store_test.cpp LIBS twip_firmware)
