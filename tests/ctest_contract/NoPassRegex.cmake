# cmake -DROOT=<source dir> -P NoPassRegex.cmake
# Fails when a CMake file of the source tree (build trees excluded) sets PASS_REGULAR_EXPRESSION:
# such a test passes on matching output even when the program crashed afterwards. Use
# loong_add_output_test() (exit code and output) instead.
file(GLOB_RECURSE _files RELATIVE "${ROOT}" "${ROOT}/CMakeLists.txt" "${ROOT}/*/CMakeLists.txt"
     "${ROOT}/*.cmake")
set(_bad "")
set(_n 0)
foreach(_f IN LISTS _files)
  if(_f MATCHES "^build" OR _f MATCHES "/build/")
    continue()
  endif()
  math(EXPR _n "${_n} + 1")
  file(READ "${ROOT}/${_f}" _text)
  if(_text MATCHES "PASS_REGULAR_EXPRESSION[ \t\r\n]+[\"$]")
    list(APPEND _bad "${_f}")
  endif()
endforeach()
if(_bad)
  message(FATAL_ERROR "PASS_REGULAR_EXPRESSION (ignores the exit code) in: ${_bad}")
endif()
message("no PASS_REGULAR_EXPRESSION in ${_n} CMake files")
