# cmake -DROOT=<repository root> -DCLANG_FORMAT=<clang-format> -P formatted.cmake
#
# Fails when a C/C++ file of the library (d3dx_compat/ and framework/) differs
# from what the root .clang-format makes of it; prints each such file. Format
# with: clang-format -i $(git ls-files 'd3dx_compat/*.[ch]' 'd3dx_compat/*.cpp' ...)
# or scripts/format.sh.
if(NOT ROOT OR NOT CLANG_FORMAT)
  message(FATAL_ERROR "usage: cmake -DROOT=<repository root> -DCLANG_FORMAT=<clang-format> -P formatted.cmake")
endif()
file(GLOB_RECURSE _files ${ROOT}/d3dx_compat/*.cpp ${ROOT}/d3dx_compat/*.h ${ROOT}/d3dx_compat/*.c
                         ${ROOT}/framework/*.cpp ${ROOT}/framework/*.h)
list(LENGTH _files _count)
if(_count LESS 50)
  message(FATAL_ERROR "found only ${_count} library sources under ${ROOT}")
endif()
set(_bad 0)
foreach(_f IN LISTS _files)
  execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run -Werror ${_f}
                  RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _rc EQUAL 0)
    file(RELATIVE_PATH _rel ${ROOT} ${_f})
    message(STATUS "not formatted: ${_rel}")
    math(EXPR _bad "${_bad} + 1")
  endif()
endforeach()
if(_bad GREATER 0)
  message(FATAL_ERROR "${_bad} of ${_count} library files differ from .clang-format (scripts/format.sh fixes them)")
endif()
message(STATUS "${_count} library files match .clang-format")
