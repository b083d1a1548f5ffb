# cmake -DREGEX=<regex> -P CheckOutput.cmake -- <command> [args...]
#
# A test judged by its exit code AND its output: runs the command, echoes what it printed, and
# fails when it exits non-zero (a crash, an abort, a sanitizer report) or when its standard
# output does not match REGEX. CTest's PASS_REGULAR_EXPRESSION alone ignores the exit code, so a
# program that printed the expected line and then crashed used to pass. Use it through
# loong_add_output_test() (LoongCompilerOptions.cmake).
set(_cmd "")
set(_after FALSE)
math(EXPR _last "${CMAKE_ARGC} - 1")
foreach(_i RANGE ${_last})
  if(_after)
    list(APPEND _cmd "${CMAKE_ARGV${_i}}")
  elseif("${CMAKE_ARGV${_i}}" STREQUAL "--")
    set(_after TRUE)
  endif()
endforeach()
if(NOT _cmd)
  message(FATAL_ERROR "CheckOutput.cmake: no command after --")
endif()
execute_process(COMMAND ${_cmd} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message("${_out}${_err}")
if(NOT "${_rc}" STREQUAL "0")
  message(FATAL_ERROR "CheckOutput.cmake: the command exited with '${_rc}' (expected 0)")
endif()
if(NOT "${_out}" MATCHES "${REGEX}")
  message(FATAL_ERROR "CheckOutput.cmake: the output does not match '${REGEX}'")
endif()
