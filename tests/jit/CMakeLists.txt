# Run-time compiled code (runtime/jit): the private compiled-code cache, its manifests, unique
# temporary names, and the sanitizers of a sanitizer build applied to run-time compiled code.
loong_add_test(jit_compile_cache_test SOURCES compile_cache_test.cpp
               LIBS loong_jit loong_solver)
if(LOONG_SANITIZE)
  target_compile_definitions(jit_compile_cache_test PRIVATE LOONG_TEST_SANITIZED=1)
endif()
