# QEMU netduinoplus2 (STM32F405) variant of the board image: the same startup code, the
# same firmware core, semihosting instead of the board's drivers.
twip_firmware_image(twip-fw-qemu
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/netduinoplus2.ld
  SOURCES main.cpp
  LIBS twip_stm32f4_startup twip_firmware)

# Boots the image in qemu-system-arm and passes on its semihosting exit status. -icount
# shift=0 makes the instruction counts it prints deterministic (cycle_counter.hpp).
find_program(TWIP_QEMU_SYSTEM_ARM qemu-system-arm)
if(TWIP_QEMU_SYSTEM_ARM)
  # The image is not in every build preset's targets: build it as the test's fixture.
  add_test(NAME qemu_image_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target twip-fw-qemu)
  set_tests_properties(qemu_image_build PROPERTIES LABELS target FIXTURES_SETUP qemu_image
                       RESOURCE_LOCK twip_cross_build)
  add_test(NAME qemu_smoke
           COMMAND ${TWIP_QEMU_SYSTEM_ARM} -M netduinoplus2 -nographic -monitor none -serial null
                   -semihosting-config enable=on,target=native -icount shift=0
                   -kernel $<TARGET_FILE:twip-fw-qemu>)
  set_tests_properties(qemu_smoke PROPERTIES LABELS target TIMEOUT 120 FIXTURES_REQUIRED qemu_image
                       PASS_REGULAR_EXPRESSION "qemu smoke: PASS")
  # The image's stack bound reads only its own objects' .su files (image_report.py).
  add_test(NAME image_report_linked_objects
           COMMAND ${TWIP_PYTHON} ${PROJECT_SOURCE_DIR}/platform/stm32f4/image_report_test.py
                   $<TARGET_FILE:twip-fw-qemu> $<TARGET_FILE_DIR:twip-fw-qemu>/twip-fw-qemu.map
                   ${CMAKE_OBJDUMP} ${TWIP_ARM_SIZE})
  set_tests_properties(image_report_linked_objects PROPERTIES LABELS target TIMEOUT 120
                       FIXTURES_REQUIRED qemu_image PASS_REGULAR_EXPRESSION "image_report_test: PASS")
else()
  message(STATUS "twip: qemu-system-arm not found, qemu_smoke not registered (install qemu-system-arm)")
endif()

# Processor-in-the-loop image: FirmwareApp over SLCAN on USART1, the host plant as time master.
twip_firmware_image(twip-pil-qemu
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/netduinoplus2.ld
  SOURCES pil_main.cpp
  LIBS twip_stm32f4_startup twip_firmware
  # FirmwareApp calls its bus through hal::CanBus; the image's only CanBus is the SLCAN one.
  INDIRECT_CALLEES SlcanCanBus)

# The PIL tests: twip-pil (sim_host/pil, a host program, built in the host tree) boots the
# image, plays the plant as lockstep time master and the operator (arm, drive frames, e-stop)
# over the SLCAN link on paper-piecewise and compares the image's torques with a host replay
# of the same frames.
set(TWIP_HOST_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/host CACHE PATH
    "host build tree that holds twip-pil, the PIL test's plant side (configured if missing)")
if(TWIP_QEMU_SYSTEM_ARM)
  add_test(NAME pil_host_build
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${TWIP_HOST_BUILD_DIR}
                   -DTARGET=twip-pil -P ${CMAKE_CURRENT_SOURCE_DIR}/build_host_tool.cmake)
  set_tests_properties(pil_host_build PROPERTIES LABELS pil FIXTURES_SETUP pil_host TIMEOUT 1200)
  add_test(NAME pil_image_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target twip-pil-qemu)
  set_tests_properties(pil_image_build PROPERTIES LABELS pil FIXTURES_SETUP pil_image
                       RESOURCE_LOCK twip_cross_build)
  add_test(NAME pil_paper_piecewise_smc_epe
           COMMAND ${TWIP_HOST_BUILD_DIR}/sim_host/pil/twip-pil
                   --image $<TARGET_FILE:twip-pil-qemu> --qemu ${TWIP_QEMU_SYSTEM_ARM}
                   --scenario ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-piecewise.toml --duration 3)
  set_tests_properties(pil_paper_piecewise_smc_epe PROPERTIES LABELS pil TIMEOUT 300
                       FIXTURES_REQUIRED "pil_host;pil_image" PASS_REGULAR_EXPRESSION "twip-pil: PASS")
  # The operator's e-stop over SLCAN 1 s after release: zero torque on that tick, axes idle.
  add_test(NAME pil_paper_piecewise_estop
           COMMAND ${TWIP_HOST_BUILD_DIR}/sim_host/pil/twip-pil
                   --image $<TARGET_FILE:twip-pil-qemu> --qemu ${TWIP_QEMU_SYSTEM_ARM}
                   --scenario ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-piecewise.toml --duration 2
                   --estop-at 1)
  set_tests_properties(pil_paper_piecewise_estop PROPERTIES LABELS pil TIMEOUT 300
                       FIXTURES_REQUIRED "pil_host;pil_image" PASS_REGULAR_EXPRESSION "twip-pil: PASS")
  # twip-param reaches the image's parameters through twip-pil's relay (--params).
  add_test(NAME pil_param_relay_host_build
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${TWIP_HOST_BUILD_DIR}
                   -DTARGET=twip-param -P ${CMAKE_CURRENT_SOURCE_DIR}/build_host_tool.cmake)
  set_tests_properties(pil_param_relay_host_build PROPERTIES LABELS pil FIXTURES_SETUP pil_param_tool TIMEOUT 1200
                       FIXTURES_REQUIRED pil_host)
  add_test(NAME pil_param_relay
           COMMAND ${PROJECT_SOURCE_DIR}/tests/pil/param_relay.sh ${TWIP_HOST_BUILD_DIR}/sim_host/pil/twip-pil
                   $<TARGET_FILE:twip-pil-qemu> ${TWIP_QEMU_SYSTEM_ARM}
                   ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-piecewise.toml
                   ${TWIP_HOST_BUILD_DIR}/platform/linux/param/twip-param)
  set_tests_properties(pil_param_relay PROPERTIES LABELS pil TIMEOUT 300
                       FIXTURES_REQUIRED "pil_host;pil_image;pil_param_tool" PASS_REGULAR_EXPRESSION "param_relay: PASS")
endif()

# The firmware core's doctest suites on the target (label target).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/target ${CMAKE_BINARY_DIR}/tests/target)
