# The experiment drivers behind the `uam` commands: each writes CSV/JSON (and figures).
# The shipped shapes, built in (builtin_shapes.hpp.in); configuring again when they change.
foreach(shape letter-s.svg torus.obj)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${PROJECT_SOURCE_DIR}/examples/shapes/${shape})
endforeach()
file(READ ${PROJECT_SOURCE_DIR}/examples/shapes/letter-s.svg UAM_SHAPE_LETTER_S)
file(READ ${PROJECT_SOURCE_DIR}/examples/shapes/torus.obj UAM_SHAPE_TORUS)
configure_file(builtin_shapes.hpp.in ${PROJECT_BINARY_DIR}/generated/uam_builtin_shapes.hpp @ONLY)

add_library(uam_experiments animation_set.cpp branch_census.cpp compare.cpp crosscheck.cpp crosscheck_order_n.cpp default_set.cpp demo.cpp merge.cpp shard.cpp
                            existence_map.cpp figures.cpp key_time_map.cpp order_region.cpp property_suite.cpp stress.cpp)
target_include_directories(uam_experiments PUBLIC ${PROJECT_SOURCE_DIR}
                                            PRIVATE ${PROJECT_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
target_link_libraries(uam_experiments PUBLIC uam::solver uam::engine uam_eval uam::comparison uam::reference uam_analysis uam_parallel
                                             uam_plotting uam_testing uam_io uam_animate Threads::Threads
                                      PRIVATE uam_warnings)
