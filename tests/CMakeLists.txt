include(GoogleTest)

add_library(uam_test_support sampling.cpp)
target_include_directories(uam_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_test_support PUBLIC uam::solver PRIVATE uam_warnings)

add_executable(uam_tests
  test_divided_differences.cpp
  test_existence.cpp
  test_motion_properties.cpp
  test_spectrum.cpp)
target_link_libraries(uam_tests PRIVATE uam_test_support uam_experiments GTest::gtest_main quadmath
                                        uam_warnings)
gtest_discover_tests(uam_tests DISCOVERY_TIMEOUT 60)
