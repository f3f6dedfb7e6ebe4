# The one parallel loop, shared by the drivers and the benchmarks.
find_package(Threads REQUIRED)
add_library(uam_parallel parallel_for.cpp)
target_include_directories(uam_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_parallel PUBLIC Threads::Threads PRIVATE uam_warnings)
