# Benchmarks (Release builds give the numbers quoted in notes): one subfolder per module.
file(GLOB _bench_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _bench_children)
foreach(_child IN LISTS _bench_children)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
    add_subdirectory(${_child})
  endif()
endforeach()
