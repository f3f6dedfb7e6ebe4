# A program that uses the installed uam package, the way a user's project would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<uam install prefix>
cmake_minimum_required(VERSION 3.20)
project(uam_examples LANGUAGES CXX)

find_package(uam CONFIG REQUIRED)

add_executable(uam_mid_vertices uam_mid_vertices.cpp)
target_link_libraries(uam_mid_vertices PRIVATE uam::uam)

add_executable(engine_tour engine_tour.cpp)
target_link_libraries(engine_tour PRIVATE uam::uam)
