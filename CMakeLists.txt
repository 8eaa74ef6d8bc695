cmake_minimum_required(VERSION 3.25)
project(twip VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TwipWarnings)

# TWIP_TARGET selects what is built: "host" (firmware core + plant simulator + host tools and
# tests) or "stm32f4" (the cross-compiled board image; needs toolchain/arm-none-eabi.cmake).
set(TWIP_TARGET "host" CACHE STRING "host | stm32f4")
set_property(CACHE TWIP_TARGET PROPERTY STRINGS host stm32f4)
option(TWIP_BUILD_TESTS "Build the doctest suites and register them with ctest" ON)
option(TWIP_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(TWIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TWIP_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)
set(TWIP_CONTROL_RATE_HZ 1000 CACHE STRING "Control loop rate in Hz (compile-time)")

include(TwipDependencies)

if(TWIP_SANITIZE)
  # vptr checks need RTTI, which firmware/ is built without (-fno-rtti).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (std::regex,
  # std::function) under the sanitizers; they stay warnings there, not errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=maybe-uninitialized)
  endif()
endif()

# twip-sim's studies, sweeps and campaigns are CPU-bound simulation: it is linked with link-time
# optimisation (9 % less CPU on a sweep; the firmware's small per-tick calls inline across files;
# results bit-identical, as x86-64 without -march has no FMA to contract into). The objects are
# fat, so every other host binary links their ordinary code without LTO's link cost (-fno-lto:
# GCC's linker plugin would otherwise run LTO on any link that meets the bytecode).
if(TWIP_TARGET STREQUAL "host" AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT TWIP_SANITIZE
   AND NOT TWIP_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-flto=auto -ffat-lto-objects)
  # A target with the TWIP_LTO property links with LTO; GCC 12 reports a false
  # -Wstringop-overflow inside std::string's operator+ once it is inlined across files there.
  add_link_options("$<IF:$<BOOL:$<TARGET_PROPERTY:TWIP_LTO>>,-flto=auto;-Wno-stringop-overflow,-fno-lto>")
endif()

if(TWIP_BUILD_FUZZ)
  # Every library gets libFuzzer's coverage instrumentation; only the targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(hal)
add_subdirectory(firmware)

if(TWIP_TARGET STREQUAL "host")
  add_subdirectory(sim_host)
  add_subdirectory(platform)
  if(TWIP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  elseif(TWIP_BUILD_FUZZ)
    enable_testing()
    add_subdirectory(tests/fuzz)
  endif()
else()
  # Cross build: the images, and ctest entries that run them under qemu-system-arm.
  enable_testing()
  add_subdirectory(platform)
endif()
