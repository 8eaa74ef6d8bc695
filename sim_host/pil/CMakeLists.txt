# twip-pil: the host side of processor-in-the-loop (QEMU netduinoplus2 image over an SLCAN
# USART link). The closed-loop test that runs it is registered in the qemu preset's tree
# (platform/qemu-netduinoplus2/CMakeLists.txt, label pil), which builds it here.
add_library(twip_pil_host STATIC
  slcan_socket_bus.cpp
  firmware_replay.cpp
  operator_checks.cpp
  pil_config_check.cpp
  qemu_process.cpp)
target_link_libraries(twip_pil_host PUBLIC twip_sim)
twip_warnings(twip_pil_host)

add_executable(twip-pil main.cpp)
target_link_libraries(twip-pil PRIVATE twip_pil_host twip_platform_linux)  # --params: any bus URL
twip_warnings(twip-pil)
