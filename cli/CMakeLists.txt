# The `uam` command: main only runs the command line, which registers one file per command.
add_library(uam_cli command.cpp command_line.cpp animate_command.cpp check_command.cpp
                    compare_command.cpp
                    crosscheck_command.cpp demo_command.cpp eval_command.cpp
                    experiments_command.cpp figure_command.cpp key_times_command.cpp map_command.cpp
                    merge_command.cpp view_command.cpp)
target_include_directories(uam_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_cli PUBLIC uam_experiments PRIVATE uam_viewer uam_animate CLI11::CLI11 uam_warnings)

add_executable(uam main.cpp)
target_link_libraries(uam PRIVATE uam_cli uam_io uam_warnings)
set_target_properties(uam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
