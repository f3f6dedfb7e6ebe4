# Independent numeric references (they never call the closed form they check).
find_package(Boost QUIET)
uam_require(Boost_FOUND libboost-dev)
add_library(uam_reference matfun.cpp ode.cpp)
add_library(uam::reference ALIAS uam_reference)
target_include_directories(uam_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_reference PUBLIC Eigen3::Eigen Boost::boost PRIVATE uam_warnings)
