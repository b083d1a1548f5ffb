# Dependency-free SVG plots for flight and validation reports.
add_library(loong_plot
  atomic_file.cpp
)
target_include_directories(loong_plot PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
loong_warnings(loong_plot)
