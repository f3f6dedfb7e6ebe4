# Independent numeric references (they never call the closed form they check).
find_package(Boost QUIET)
uam_require(Boost_FOUND libboost-dev)
find_package(Ceres QUIET)
uam_require(Ceres_FOUND libceres-dev)
find_package(PkgConfig QUIET)
uam_require(PKG_CONFIG_FOUND pkg-config)
pkg_check_modules(MPFR QUIET IMPORTED_TARGET mpfr)
uam_require(MPFR_FOUND libmpfr-dev)
find_path(MPREAL_INCLUDE_DIR mpreal.h)
uam_require(MPREAL_INCLUDE_DIR libmpfrc++-dev)
# The matrix-function path (matfun.hpp) alone, Eigen only: the engine's Solver::kMatfun.
add_library(uam_matfun matfun.cpp matrix_exponential.cpp matrix_logarithm.cpp)
target_include_directories(uam_matfun PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(uam_matfun PUBLIC uam_solver PRIVATE $<BUILD_INTERFACE:uam_warnings>)
set_target_properties(uam_matfun PROPERTIES EXPORT_NAME matfun)

add_library(uam_reference high_precision.cpp high_precision_order_n.cpp mpreal_matrix.cpp least_squares.cpp
                          least_squares_order_n.cpp ode.cpp screw.cpp thesis.cpp)
add_library(uam::reference ALIAS uam_reference)
target_include_directories(uam_reference PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_include_directories(uam_reference SYSTEM PRIVATE ${MPREAL_INCLUDE_DIR})
target_link_libraries(uam_reference PUBLIC uam_solver uam_matfun Eigen3::Eigen Boost::boost PRIVATE Ceres::ceres PkgConfig::MPFR gmp
                                                                          uam_warnings)
