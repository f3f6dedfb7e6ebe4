# libFuzzer targets (configure with clang and -DUAM_BUILD_FUZZERS=ON; scripts/fuzz.sh does).
foreach(target eval_line_fuzzer solver_doubles_fuzzer output_writer_fuzzer command_line_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE uam_experiments uam_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
