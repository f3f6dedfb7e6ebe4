# The closed-form solver: poses -> motions (SAM, UAM from rest, UAM through a midpoint).
add_library(uam_solver
  divided_differences.cpp
  existence.cpp
  kernels.cpp
  pose.cpp
  solve.cpp
  spectrum.cpp)
add_library(uam::solver ALIAS uam_solver)
target_include_directories(uam_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_solver PUBLIC Eigen3::Eigen PRIVATE uam_warnings)
