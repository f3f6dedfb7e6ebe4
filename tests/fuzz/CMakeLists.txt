# libFuzzer targets (configure with clang and -DUAM_BUILD_FUZZERS=ON; scripts/fuzz.sh does);
# each links only the layer it drives.
set(uam_fuzz_eval_line_fuzzer uam_experiments)
set(uam_fuzz_solver_doubles_fuzzer uam::solver)
set(uam_fuzz_output_writer_fuzzer uam_io)
set(uam_fuzz_command_line_fuzzer uam_cli)
foreach(target eval_line_fuzzer solver_doubles_fuzzer output_writer_fuzzer command_line_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${uam_fuzz_${target}} uam_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
