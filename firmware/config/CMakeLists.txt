# Configuration: FirmwareConfig and its parameter table (every settable field once), the
# configuration an image is built with (a header generated from a robot file), and the
# two-copy flash parameter store that keeps it across power cycles.
target_sources(twip_firmware PRIVATE firmware_config.cpp param_table.cpp compiled_config.cpp param_store.cpp param_server.cpp)
set(TWIP_ROBOT_HEADER "${PROJECT_SOURCE_DIR}/firmware/config/generated/wip_bot.hpp" CACHE FILEPATH
    "Generated robot header (twip-robot-header) an image is built with")
if(NOT EXISTS "${TWIP_ROBOT_HEADER}")
  message(FATAL_ERROR "TWIP_ROBOT_HEADER: ${TWIP_ROBOT_HEADER} does not exist (generate it with twip-robot-header)")
endif()
# compiled_config.cpp includes "twip_robot_header.hpp", which forwards to the chosen header.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/generated/twip_robot_header.hpp.in"
     "#pragma once\n// Written by CMake: the robot header TWIP_ROBOT_HEADER names.\n#include \"@TWIP_ROBOT_HEADER@\"\n")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/generated/twip_robot_header.hpp.in"
               "${CMAKE_CURRENT_BINARY_DIR}/generated/twip_robot_header.hpp" @ONLY)
target_include_directories(twip_firmware PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
set_source_files_properties(compiled_config.cpp PROPERTIES OBJECT_DEPENDS "${TWIP_ROBOT_HEADER}")
