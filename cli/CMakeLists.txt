# The one `loong` executable; each subcommand is one file cmd_<name>.cpp.
add_executable(loong main.cpp commands.cpp cmd_corridor.cpp)
target_link_libraries(loong PRIVATE loong_symbolic loong_corridor CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
loong_warnings(loong)
