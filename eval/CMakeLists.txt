# `uam eval`, the machine contract, as a library (include/uam/eval.hpp): its two readers (the
# plain-line scanner and nlohmann::json), its writer and run_eval, over the engine alone.
add_library(uam_eval eval.cpp eval_plain_reader.cpp)
add_library(uam::eval ALIAS uam_eval)
target_include_directories(uam_eval PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_eval PUBLIC uam::engine
                               PRIVATE uam_io uam_parallel
                                       $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                                       $<BUILD_INTERFACE:uam_warnings>)
set_target_properties(uam_eval PROPERTIES EXPORT_NAME eval)
