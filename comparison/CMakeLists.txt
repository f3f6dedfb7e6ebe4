# Comparison motions (lerp, polar, alexa, bisam, polysam, polyuam) and the one motion interface
# the experiments measure; built on the closed-form solver.
add_library(uam_comparison catalog.cpp matrix_interpolation.cpp polyuam.cpp sam_splines.cpp)
add_library(uam::comparison ALIAS uam_comparison)
target_include_directories(uam_comparison PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(uam_comparison PROPERTIES EXPORT_NAME comparison)
target_link_libraries(uam_comparison PUBLIC uam::solver PRIVATE $<BUILD_INTERFACE:uam_warnings>)
