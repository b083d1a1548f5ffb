# Compiles generated C at run time into a shared object and loads it (dlopen): how `loong
# validate`, `loong sim` and `loong bench` run the solver of an airframe they were not built with.
add_library(loong_jit shared_library.cpp c_compiler.cpp)
target_include_directories(loong_jit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_jit PUBLIC ${CMAKE_DL_LIBS})
loong_warnings(loong_jit)
