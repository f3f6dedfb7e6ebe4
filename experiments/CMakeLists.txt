# The experiment drivers behind the `uam` commands: each writes CSV/JSON (and figures).
add_library(uam_experiments branch_census.cpp compare.cpp crosscheck.cpp crosscheck_order_n.cpp default_set.cpp demo.cpp merge.cpp shard.cpp
                            existence_map.cpp figures.cpp key_time_map.cpp order_region.cpp property_suite.cpp stress.cpp)
target_include_directories(uam_experiments PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(uam_experiments PUBLIC uam::solver uam::engine uam_eval uam::comparison uam::reference uam_analysis uam_parallel
                                             uam_plotting uam_testing uam_io Threads::Threads
                                      PRIVATE uam_warnings)
