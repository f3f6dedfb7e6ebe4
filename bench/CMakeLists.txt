# Google Benchmark suites: the closed form against the numeric references (docs/performance.md).
find_package(benchmark QUIET)
uam_require(benchmark_FOUND libbenchmark-dev)
add_executable(uam_bench bench_animate.cpp bench_batch.cpp bench_branches.cpp bench_closed_form.cpp bench_eval.cpp bench_key_times.cpp
                         bench_references.cpp bench_viewer.cpp
                         inputs.cpp)
target_link_libraries(uam_bench PRIVATE uam_testing uam_parallel uam::reference uam_experiments
                                        uam_viewer uam_animate PkgConfig::HTTPLIB
                                        benchmark::benchmark
                                        uam_warnings)
set_target_properties(uam_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The ratio table of docs/performance.md from the benchmark JSON.
add_executable(uam_bench_report report.cpp)
target_link_libraries(uam_bench_report PRIVATE nlohmann_json::nlohmann_json uam_warnings)
set_target_properties(uam_bench_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
