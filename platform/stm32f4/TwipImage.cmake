# twip_firmware_image(<name> LINKER_SCRIPT <ld> SOURCES <src...> [LIBS <lib...>]
#                     [INDIRECT_CALLEES <name part...>])
# Links <name>.elf for a Cortex-M4F and, after every link:
#   <name>.bin, <name>.hex      raw and Intel-hex images for flashing
#   <name>.map                  the linker map
#   <name>.report.txt           flash/RAM/stack against the budgets (image_report.py);
#                               the build FAILS when a budget is exceeded.
# INDIRECT_CALLEES names every possible target of the image's calls through a pointer (an
# interface's implementations), so the stack bound stays sound; without it any indirect call
# fails the stack check.
# The heap is banned at link time: malloc & co. are --wrap'ed to __wrap_* symbols that
# nothing defines, so any use of malloc/calloc/realloc/free (and so of new/delete, or of
# newlib code that allocates, such as printf) ends the link with
# "undefined reference to `__wrap_malloc'". tests: twip-heap-probe.
set(TWIP_FLASH_BUDGET 98304 CACHE STRING "bytes of flash an image may use (96 KiB)")
set(TWIP_RAM_BUDGET 24576 CACHE STRING "bytes of static RAM (.data + .bss) an image may use (24 KiB)")
set(TWIP_STACK_BUDGET 4096 CACHE STRING "bytes of worst-case main stack an image may use (4 KiB)")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Cached: twip_firmware_image() is also called from other platform directories.
set(TWIP_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "")
set(TWIP_IMAGE_REPORT ${CMAKE_CURRENT_LIST_DIR}/image_report.py CACHE INTERNAL "")

function(twip_firmware_image name)
  cmake_parse_arguments(I "" "LINKER_SCRIPT" "SOURCES;LIBS;INDIRECT_CALLEES" ${ARGN})
  list(JOIN I_INDIRECT_CALLEES "," indirect_callees)
  add_executable(${name} ${I_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${I_LINKER_SCRIPT};${PROJECT_SOURCE_DIR}/platform/stm32f4/sections.ld")
  target_link_libraries(${name} PRIVATE ${I_LIBS})
  twip_warnings(${name})
  twip_firmware_flags(${name})
  target_link_options(${name} PRIVATE
    -T${I_LINKER_SCRIPT} -L${PROJECT_SOURCE_DIR}/platform/stm32f4
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map
    -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
    -Wl,--wrap=_malloc_r,--wrap=_calloc_r,--wrap=_realloc_r,--wrap=_free_r)
  set(out $<TARGET_FILE_DIR:${name}>/${name})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> ${out}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${name}> ${out}.hex
    COMMAND ${TWIP_PYTHON} ${TWIP_IMAGE_REPORT} --elf $<TARGET_FILE:${name}>
            --objdump ${CMAKE_OBJDUMP} --size ${TWIP_ARM_SIZE}
            --map ${out}.map
            --flash-budget ${TWIP_FLASH_BUDGET} --ram-budget ${TWIP_RAM_BUDGET}
            --stack-budget ${TWIP_STACK_BUDGET} --out ${out}.report.txt
            --indirect-callees "${indirect_callees}"
    VERBATIM)
endfunction()
