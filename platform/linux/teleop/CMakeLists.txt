# twip-teleop: the operator's remote (keyboard, joystick, script) sending drive frames.
add_library(twip_teleop STATIC teleop_args.cpp operator_console.cpp terminal_keys.cpp joystick_state.cpp status_line.cpp)
target_link_libraries(twip_teleop PUBLIC twip_platform_linux twip_sim)
twip_warnings(twip_teleop)

add_executable(twip-teleop teleop_main.cpp)
target_link_libraries(twip-teleop PRIVATE twip_teleop)
twip_warnings(twip-teleop)
