# Small programs that use loong. c_model/ is C only: it links code generated at build time.
add_subdirectory(c_model)
