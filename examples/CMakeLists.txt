# Small programs that use loong, C only: they link code generated at build time.
#   c_model/   the continuous model of an airframe
#   c_solver/  the whole SQP-RTI solver flying a straight path in closed loop
add_subdirectory(c_model)
add_subdirectory(c_solver)
