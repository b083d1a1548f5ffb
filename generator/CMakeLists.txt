# The symbolic engine (expressions, AD, simplification, CSE), the C emitter and the models.
add_library(loong_symbolic
  symbolic/expr.cpp
)
target_include_directories(loong_symbolic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loong_symbolic PUBLIC fmt::fmt)
loong_warnings(loong_symbolic)
