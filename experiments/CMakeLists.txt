# Experiment drivers behind the one `uam` command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(uam_experiments canvas.cpp command_line.cpp compare.cpp conditioning.cpp crosscheck.cpp default_set.cpp demo.cpp eval.cpp existence_criteria.cpp figures.cpp
                            existence_map.cpp measures.cpp motion_drawing.cpp named_configurations.cpp property_suite.cpp output.cpp sampling.cpp stress.cpp structured_sampling.cpp svg.cpp)
target_include_directories(uam_experiments PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(uam_experiments PUBLIC uam::solver uam::comparison uam::reference nlohmann_json::nlohmann_json
                                             Threads::Threads PkgConfig::CAIRO
                                      PRIVATE CLI11::CLI11 uam_warnings)

add_executable(uam main.cpp)
target_link_libraries(uam PRIVATE uam_experiments uam_warnings)
set_target_properties(uam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
