# Runtime modules: each subfolder (planning/, sim/, reference/, ...) is one library with its own
# CMakeLists.txt, added here in alphabetical order.
file(GLOB _runtime_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _runtime_children)
foreach(_child IN LISTS _runtime_children)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
    add_subdirectory(${_child})
  endif()
endforeach()
