# twip_warnings(<target>): the project's warning set; every project target uses it.
function(twip_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
  # clang's -Wconversion includes -Wsign-conversion, which GCC's (the project's compiler)
  # leaves out for C++; the fuzz preset's clang keeps GCC's set.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(${target} PRIVATE -Wno-sign-conversion)
  endif()
endfunction()

# twip_firmware_flags(<target>): the rules for code that runs on the robot
# (no exceptions, no RTTI, Eigen forbidden to allocate).
function(twip_firmware_flags target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  target_compile_definitions(${target} PUBLIC EIGEN_NO_MALLOC EIGEN_DONT_VECTORIZE_IF_UNSUPPORTED)
endfunction()
