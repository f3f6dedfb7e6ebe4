# Test support shared by the tests, the benchmarks and the stress and cross-check drivers:
# seeded sampling of configurations in every regime, structured maps in general position,
# seeds, and the quad-precision series oracles (header only).
add_library(uam_testing sampling.cpp structured_sampling.cpp)
target_include_directories(uam_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_testing PUBLIC uam::solver PRIVATE uam_warnings)
