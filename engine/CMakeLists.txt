# The one engine behind every door (include/uam/engine.hpp, measures.hpp): a Problem -> the
# solver that builds it (closed forms, key times, splines, comparison motions, the matfun path),
# a SolvedMotion every caller reads the same way, batches, and the measures.
add_library(uam_engine batch.cpp measures.cpp measures_json.cpp problem_checks.cpp
                       solve_problem.cpp solved_motion.cpp)
add_library(uam::uam ALIAS uam_engine)
add_library(uam::engine ALIAS uam_engine)
target_include_directories(uam_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(uam_engine PUBLIC uam::solver
                                 PRIVATE uam::comparison uam_matfun uam_analysis uam_parallel
                                         $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                                         $<BUILD_INTERFACE:uam_warnings>)
set_target_properties(uam_engine PROPERTIES OUTPUT_NAME uam EXPORT_NAME uam
                                            POSITION_INDEPENDENT_CODE ON)
