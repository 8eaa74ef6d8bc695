# twip-plant: the plant simulator as the robot's bus (emulated ODrives + IMU, lockstep master)
# over a real bus (platform/linux's CAN backends). Built next to twip-fw, as
# <build>/platform/linux/twip-plant, the path the scripts and the README use.
add_executable(twip-plant main.cpp plant_args.cpp)
target_link_libraries(twip-plant PRIVATE twip_platform_linux twip_platform_linux_rt twip_sim)
set_target_properties(twip-plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/platform/linux)
twip_warnings(twip-plant)
