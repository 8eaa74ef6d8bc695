# twip-param's parts in process (text, TOML, command line, client against the ParamServer).
if(TARGET twip-param)
  twip_add_test(param_tool_test LABEL unit SOURCES param_tool_test.cpp LIBS twip_param_tool twip_sim)
  target_compile_definitions(param_tool_test PRIVATE TWIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
