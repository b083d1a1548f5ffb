# Dependency-free SVG plots for flight and validation reports.
add_library(loong_plot
  atomic_file.cpp
  svg.cpp
  ticks.cpp
  colormap.cpp
  axes.cpp
  line_plot.cpp
  top_view_plot.cpp
  bar_chart.cpp
)
target_include_directories(loong_plot PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
loong_warnings(loong_plot)
