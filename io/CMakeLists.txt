# Numbers as text, and result files: atomic writes, recorded runs (manifest.json) and the exit codes of `uam`.
add_library(uam_io number_text.cpp output.cpp)
target_include_directories(uam_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(uam_io PROPERTIES EXPORT_NAME io)
# nlohmann::json is header-only: nothing of it is linked by an installed consumer.
target_link_libraries(uam_io PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                             PRIVATE $<BUILD_INTERFACE:uam_warnings>)
