# Cross toolchain for the STM32F4 board (Cortex-M4F) with Debian's packages:
#   gcc-arm-none-eabi, binutils-arm-none-eabi, libnewlib-arm-none-eabi,
#   libstdc++-arm-none-eabi-newlib  (toolchain/install-deps.sh cross installs them).
# Use through the presets: cmake --preset stm32f4 (or qemu).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
find_program(CMAKE_OBJCOPY arm-none-eabi-objcopy REQUIRED)
find_program(CMAKE_OBJDUMP arm-none-eabi-objdump REQUIRED)
find_program(TWIP_ARM_SIZE arm-none-eabi-size REQUIRED)

# Compiler checks build a static library: a test executable would need our startup code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Cortex-M4F with its single-precision FPU, hard-float calling convention (floats in s0..s15).
set(TWIP_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# -ffunction-sections/-fdata-sections + --gc-sections drop what is not referenced.
# -fno-math-errno lets sqrtf compile to vsqrt.f32 (errno is never read on the board).
# -fstack-usage writes a .su file per object; platform/stm32f4/image_report.py sums those of an image's linked objects.
set(TWIP_ARM_COMMON_FLAGS "${TWIP_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-math-errno -fstack-usage")
set(CMAKE_C_FLAGS_INIT "${TWIP_ARM_COMMON_FLAGS}")
# No exceptions, no RTTI; function-local statics need no guard (single thread of control
# plus ISRs that never construct objects); startup.cpp makes __cxa_atexit a no-op.
set(CMAKE_CXX_FLAGS_INIT "${TWIP_ARM_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${TWIP_ARM_CPU_FLAGS}")
# newlib-nano (small libc); no crt0: platform/stm32f4/startup.cpp is the reset handler.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${TWIP_ARM_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Search the cross sysroot for libraries and headers, the host for programs. Packages may
# come from the host: Eigen is header-only and its CMake package lives in /usr/share.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
