# Compiles generated C at run time into a shared object and loads it (dlopen): how `loong
# validate`, `loong sim` and `loong bench` run the solver of an airframe they were not built with.
add_library(loong_jit shared_library.cpp c_compiler.cpp compile_cache.cpp)
target_include_directories(loong_jit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_jit PUBLIC ${CMAKE_DL_LIBS})
loong_warnings(loong_jit)
if(LOONG_SANITIZE)
  # Code compiled at run time gets the sanitizers of the build at the build's -O1 (appended last,
  # so it replaces the caller's -O2/-O3), without UBSan's alignment and null checks: on every
  # load through the in[]/out[] pointers of generated code they made the compile 4.6 times
  # longer (default solver, machine under load: plain -O1 20 s, ASan 28 s, ASan + full UBSan
  # 86 s, ASan + UBSan without alignment,null 19 s). Out-of-bounds accesses stay ASan's, a null
  # dereference still faults.
  target_compile_definitions(loong_jit PRIVATE
    LOONG_JIT_SANITIZE_FLAGS="-fsanitize=address,undefined -fno-sanitize=alignment,null -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1")
endif()
