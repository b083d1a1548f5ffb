# Compiler settings shared by every target of ours: warnings as errors, ccache, sanitizers.
find_program(LOONG_CCACHE ccache)
if(LOONG_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${LOONG_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LOONG_CCACHE})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O3 -DNDEBUG")

if(LOONG_SANITIZE)
  # -O1 keeps numerical test suites (CVODE, Ipopt) fast enough under ASan.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Applied per target (not globally) so third-party code never sees -Werror.
function(loong_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                         $<$<COMPILE_LANGUAGE:CXX>:-Wno-missing-field-initializers>)
endfunction()

# Adds every direct subfolder of the current source folder that has a CMakeLists.txt, in
# alphabetical order: a new module is a new folder, with no shared list to edit.
function(loong_add_module_subdirectories)
  file(GLOB _children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _children)
  foreach(_child IN LISTS _children)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
      add_subdirectory(${_child})
    endif()
  endforeach()
endfunction()

# loong_add_output_test(NAME <name> MATCH <regex> COMMAND <command> [args...])
# A test that passes only when the command exits 0 AND its output matches <regex>
# (cmake/CheckOutput.cmake); never PASS_REGULAR_EXPRESSION, which ignores the exit code.
function(loong_add_output_test)
  cmake_parse_arguments(T "" "NAME;MATCH" "COMMAND" ${ARGN})
  add_test(NAME ${T_NAME}
           COMMAND ${CMAKE_COMMAND} "-DREGEX=${T_MATCH}" -P
                   ${PROJECT_SOURCE_DIR}/cmake/CheckOutput.cmake -- ${T_COMMAND})
endfunction()
