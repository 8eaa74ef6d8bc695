# twip_firmware: the portable control core. Runs unchanged in SIL, HIL, PIL and on the board.
# Each subfolder adds its sources with target_sources(twip_firmware PRIVATE ...).
add_library(twip_firmware STATIC)
target_include_directories(twip_firmware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twip_firmware PUBLIC Eigen3::Eigen twip_hal)
target_compile_definitions(twip_firmware PUBLIC TWIP_CONTROL_RATE_HZ=${TWIP_CONTROL_RATE_HZ})
twip_warnings(twip_firmware)
twip_firmware_flags(twip_firmware)

foreach(part model estimation control supervisor loop protocol config app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
