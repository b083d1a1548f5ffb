# An embedder's project: finds an installed loong and generates a solver for an airframe.
cmake_minimum_required(VERSION 3.25)
project(loong_consumer LANGUAGES C)
find_package(loong REQUIRED)
loong_add_solver(racer AIRFRAME ${AIRFRAME})
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE racer)
