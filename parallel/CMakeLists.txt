# The one parallel loop, shared by the drivers and the benchmarks.
find_package(Threads REQUIRED)
add_library(uam_parallel parallel_for.cpp)
target_include_directories(uam_parallel PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(uam_parallel PROPERTIES EXPORT_NAME parallel)
target_link_libraries(uam_parallel PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:uam_warnings>)
