# The firmware library must not reference the heap, exceptions or stdio (issue 3 rules).
add_test(NAME firmware_symbols
         COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DLIB=$<TARGET_FILE:twip_firmware>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
set_tests_properties(firmware_symbols PROPERTIES LABELS unit)

# The same check on a library that does all of it must flag each kind.
add_library(twip_symbols_forbidden_fixture STATIC forbidden_fixture.cpp)
add_test(NAME firmware_symbols_detects_violations
         COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF}
                 -DLIB=$<TARGET_FILE:twip_symbols_forbidden_fixture>
                 "-DEXPECT=malloc,free,operator new,operator delete,__cxa_throw,__cxa_allocate_exception,printf,std::cout,std::__throw_out_of_range"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
set_tests_properties(firmware_symbols_detects_violations PROPERTIES LABELS unit)
