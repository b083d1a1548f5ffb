# The one `loong` executable; each subcommand lives beside the module it drives.
add_executable(loong main.cpp)
target_link_libraries(loong PRIVATE loong_symbolic CLI11::CLI11 fmt::fmt)
loong_warnings(loong)
