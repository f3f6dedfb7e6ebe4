# Analysis of motions and configurations: measures along a motion, the analytic existence
# criteria, the conditioning of a configuration, and named configurations.
add_library(uam_analysis conditioning.cpp existence_criteria.cpp iterative_eigenvalues.cpp
                         measures.cpp named_configurations.cpp)
target_include_directories(uam_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(uam_analysis PROPERTIES EXPORT_NAME analysis)
target_link_libraries(uam_analysis PUBLIC uam::solver uam::comparison PRIVATE $<BUILD_INTERFACE:uam_warnings>)
