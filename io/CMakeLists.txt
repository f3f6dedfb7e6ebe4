# Numbers as text, and result files: atomic writes, recorded runs (manifest.json) and the exit codes of `uam`.
add_library(uam_io number_text.cpp output.cpp)
target_include_directories(uam_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_io PUBLIC nlohmann_json::nlohmann_json PRIVATE uam_warnings)
