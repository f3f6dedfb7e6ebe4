# Comparison motions (lerp, polar, alexa, bisam, polysam, polyuam) and the one motion interface
# the experiments measure; built on the closed-form solver.
add_library(uam_comparison catalog.cpp matrix_interpolation.cpp polyuam.cpp sam_splines.cpp)
add_library(uam::comparison ALIAS uam_comparison)
target_include_directories(uam_comparison PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_comparison PUBLIC uam::solver PRIVATE uam_warnings)
