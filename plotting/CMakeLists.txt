# Figures: one cairo canvas written as PNG and SVG, and the drawing of motions on it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(uam_plotting canvas.cpp motion_drawing.cpp)
target_include_directories(uam_plotting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_plotting PUBLIC uam_analysis PRIVATE uam_io PkgConfig::CAIRO
                                                                uam_warnings)
