# twip-teleop: its parts in process, and the program itself on a pseudo-terminal, a FIFO
# standing in for /dev/input/js0, and a script, each sending to a UDP port of the test.
if(TARGET twip-teleop)
  twip_add_test(teleop_tests LABEL unit SOURCES teleop_parts_test.cpp LIBS twip_teleop)
  twip_add_test(teleop_program_test LABEL integration SOURCES teleop_program_test.cpp LIBS twip_teleop TIMEOUT 120)
  target_compile_definitions(teleop_program_test PRIVATE TWIP_TELEOP_BIN="$<TARGET_FILE:twip-teleop>")
  add_dependencies(teleop_program_test twip-teleop)
endif()
