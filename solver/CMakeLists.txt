# The closed-form solver: poses -> motions (SAM, UAM from rest, UAM through a midpoint).
# Its public API is include/uam/uam.hpp (and engine.hpp over it); the headers here are internal
# (not installed).
add_library(uam_solver
  banded_solve.cpp
  branches.cpp
  cosh_sinh_series.cpp
  divided_differences.cpp
  eigen_basis.cpp
  existence.cpp
  frames.cpp
  kernels.cpp
  key_time_spectrum.cpp
  key_times.cpp
  matrix_function.cpp
  mittag_leffler.cpp
  motion.cpp
  order_n.cpp
  order_n_branches.cpp
  pencil_motion.cpp
  pose.cpp
  public_api.cpp
  solve.cpp
  spectrum.cpp
  uam_spline.cpp
  vocabulary.cpp)
add_library(uam::solver ALIAS uam_solver)
target_include_directories(uam_solver PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                                             $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(uam_solver PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:uam_warnings>)
target_compile_features(uam_solver PUBLIC cxx_std_20)
set_target_properties(uam_solver PROPERTIES EXPORT_NAME solver)
