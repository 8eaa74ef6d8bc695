# Fails when a static library or object references the heap, exceptions or stdio: the
# firmware's no-heap, no-exceptions, no-I/O rule, checked on what the compiler emitted: the
# ELF symbol tables, read by readelf (nm would list a fat LTO object's bytecode symbols through
# GCC's plugin, where builtins such as malloc and printf are not references).
#   cmake -DREADELF=<readelf> -DLIB=<archive> [-DEXPECT=<name,name...>] -P check_symbols.cmake
# With EXPECT the check is inverted, to prove it can fail: it succeeds only when it finds
# forbidden symbols and each EXPECT entry is a substring of one of them.

if(NOT READELF OR NOT LIB)
  message(FATAL_ERROR "usage: cmake -DREADELF=<readelf> -DLIB=<library> [-DEXPECT=...] -P check_symbols.cmake")
endif()
execute_process(COMMAND ${READELF} -sW -C ${LIB} OUTPUT_VARIABLE listing ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_symbols: '${READELF} -sW -C ${LIB}' failed: ${err}")
endif()

# Whole symbol names (an optional @version suffix aside), so "free" does not match "freeze".
set(c_names
  malloc calloc realloc free aligned_alloc posix_memalign memalign valloc
  _malloc_r _calloc_r _realloc_r _free_r
  __cxa_throw __cxa_allocate_exception __cxa_rethrow __cxa_begin_catch
  printf fprintf sprintf snprintf vprintf vfprintf vsprintf vsnprintf dprintf
  puts fputs putchar fputc putc fopen fclose fread fwrite fflush fgets fgetc getc getchar
  scanf fscanf sscanf perror stdin stdout stderr _impure_ptr __iob_func)
list(JOIN c_names "|" c_alt)
set(whole "^(${c_alt})(@.*)?$")
# C++ names, matched from the start of the demangled symbol.
set(prefix "^(operator new|operator delete|std::__throw_|std::cout|std::cerr|std::clog|std::cin|std::ios_base::Init|std::basic_ostream|std::basic_istream|std::basic_filebuf|std::basic_ofstream|std::basic_ifstream)")

string(REPLACE "\n" ";" lines "${listing}")
set(found "")
foreach(line IN LISTS lines)
  # readelf lines are "<num>: <value> <size> <type> <bind> <vis> <ndx> <name>"; keep the name.
  if(line MATCHES "^ *[0-9]+: [0-9a-fA-F]+ +[0-9]+ [A-Z_]+ +[A-Z_]+ +[A-Z_]+ +[A-Z0-9_]+ (.+)$")
    set(name "${CMAKE_MATCH_1}")
    if(name MATCHES "${whole}" OR name MATCHES "${prefix}")
      list(APPEND found "${name}")
    endif()
  endif()
endforeach()
list(REMOVE_DUPLICATES found)

if(NOT DEFINED EXPECT)
  if(found)
    list(JOIN found "\n  " shown)
    message(FATAL_ERROR "check_symbols: ${LIB} references forbidden symbols:\n  ${shown}")
  endif()
  message(STATUS "check_symbols: ${LIB}: no heap, exception or stdio symbols")
  return()
endif()

string(REPLACE "," ";" expected "${EXPECT}")
foreach(want IN LISTS expected)
  set(hit FALSE)
  foreach(name IN LISTS found)
    string(FIND "${name}" "${want}" at)
    if(NOT at EQUAL -1)
      set(hit TRUE)
    endif()
  endforeach()
  if(NOT hit)
    message(FATAL_ERROR "check_symbols: expected to flag '${want}' in ${LIB}, found only: ${found}")
  endif()
endforeach()
message(STATUS "check_symbols: ${LIB}: flagged as expected: ${found}")
