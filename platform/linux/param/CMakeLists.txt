# twip-param: the firmware's parameters over any bus (list, get, set, save, reset, dump, load).
add_library(twip_param_tool STATIC param_args.cpp param_client.cpp param_text.cpp)
target_link_libraries(twip_param_tool PUBLIC twip_platform_linux twip_scenario)
twip_warnings(twip_param_tool)

add_executable(twip-param twip_param_main.cpp)
target_link_libraries(twip-param PRIVATE twip_param_tool)
twip_warnings(twip-param)
