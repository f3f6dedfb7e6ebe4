include(GoogleTest)

add_library(uam_test_support process.cpp)
target_include_directories(uam_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_test_support PUBLIC uam::solver nlohmann_json::nlohmann_json PRIVATE uam_warnings)
target_compile_definitions(uam_test_support PRIVATE UAM_BINARY="$<TARGET_FILE:uam>")

# Three suites by the layer they test, each linking only that layer: the solver (no references,
# no cairo, no command line), the independent references against it, and the drivers and the
# `uam` command as a user runs it.
add_executable(uam_solver_tests
  test_adversarial.cpp
  test_banded_solve.cpp
  test_divided_differences.cpp
  test_existence.cpp
  test_frames.cpp
  test_hyperbolic.cpp
  test_key_time_spectrum.cpp
  test_key_times.cpp
  test_matrix_function.cpp
  test_motion_properties.cpp
  test_pose.cpp
  test_spectrum.cpp
  test_structured_family.cpp
  test_uam_spline.cpp)
target_link_libraries(uam_solver_tests PRIVATE uam::solver uam_testing uam_analysis
                                               GTest::gtest_main quadmath uam_warnings)

add_executable(uam_reference_tests
  test_branches.cpp
  test_cosh_sinh_series.cpp
  test_flat_first_pose.cpp
  test_order_n.cpp
  test_reference_high_precision.cpp
  test_reference_least_squares.cpp
  test_reference_matfun.cpp
  test_reference_ode.cpp
  test_thesis_errata.cpp
  test_thesis_transcription.cpp)
target_link_libraries(uam_reference_tests PRIVATE uam::solver uam::reference uam_testing
                                                  uam_analysis nlohmann_json::nlohmann_json
                                                  GTest::gtest_main uam_warnings)
# The thesis ledger test reads docs/thesis-ledger.csv, docs/thesis-errata.md and README.md.
target_compile_definitions(uam_reference_tests PRIVATE UAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(uam_driver_tests
  test_compare.cpp
  test_comparison_motions.cpp
  test_crosscheck.cpp
  test_eval.cpp
  test_eval_plain_reader.cpp
  test_existence_map.cpp
  test_figures.cpp
  test_golden.cpp
  test_hostile_input.cpp
  test_measures.cpp
  test_order_region.cpp
  test_number_text.cpp
  test_property_suite.cpp
  test_shape.cpp
  test_shards.cpp)
target_link_libraries(uam_driver_tests PRIVATE uam_test_support uam_experiments uam_animate GTest::gtest_main
                                               uam_warnings)
target_compile_definitions(uam_driver_tests PRIVATE UAM_GOLDEN_DIR="${UAM_GOLDEN_DIR}")
add_dependencies(uam_driver_tests uam)

# `uam view`'s server and API over HTTP on loopback (cpp-httplib's client).
add_executable(uam_viewer_tests test_viewer_server.cpp)
target_link_libraries(uam_viewer_tests PRIVATE uam_viewer uam_experiments PkgConfig::HTTPLIB
                                               GTest::gtest_main uam_warnings)

# The viewer's page in headless Chromium, driven through Selenium (tests/browser).
find_program(UAM_CHROMIUM chromium)
find_program(UAM_CHROMEDRIVER chromedriver)
execute_process(COMMAND /usr/bin/python3 -c "import selenium, pytest" RESULT_VARIABLE uam_selenium
                OUTPUT_QUIET ERROR_QUIET)
if(NOT UAM_CHROMIUM OR NOT UAM_CHROMEDRIVER OR NOT uam_selenium EQUAL 0)
  message(FATAL_ERROR "uam: the browser tests need chromium, chromium-driver, python3-selenium "
                      "and python3-pytest (or run scripts/install-deps.sh)")
endif()
add_test(NAME Browser.ViewerPage
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/browser)
set_tests_properties(Browser.ViewerPage PROPERTIES
  ENVIRONMENT "UAM_BINARY=$<TARGET_FILE:uam>;UAM_VIEWER_ASSETS=${PROJECT_SOURCE_DIR}/viewer/assets"
  LABELS browser TIMEOUT 600)

# `uam animate`'s files as their readers read them (tests/animate): the Khronos glTF-Validator
# (node) and three.js in headless Chromium, from npm (scripts/install-deps.sh runs npm ci).
find_program(UAM_NODE node)
find_program(UAM_FFPROBE ffprobe)
if(NOT UAM_NODE OR NOT UAM_FFPROBE OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/animate/node_modules/three/package.json
   OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/animate/node_modules/gltf-validator/package.json)
  message(FATAL_ERROR "uam: the animation tests need node, ffmpeg and the npm packages of "
                      "tests/animate (run scripts/install-deps.sh, which runs npm ci there)")
endif()
add_test(NAME Animate.Exports
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/animate)
set_tests_properties(Animate.Exports PROPERTIES
  ENVIRONMENT "UAM_BINARY=$<TARGET_FILE:uam>;UAM_VIEWER_ASSETS=${PROJECT_SOURCE_DIR}/viewer/assets"
  LABELS browser TIMEOUT 600)

if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # quadmath.h (the quad-precision oracles) lives in GCC's own include directory, which clang
  # does not search: added after every other one, so that nothing else is taken from it.
  execute_process(COMMAND gcc -print-file-name=include OUTPUT_VARIABLE uam_gcc_include
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  target_compile_options(uam_solver_tests PRIVATE -idirafter ${uam_gcc_include})
endif()
foreach(suite uam_solver_tests uam_reference_tests uam_driver_tests uam_viewer_tests)
  gtest_discover_tests(${suite} DISCOVERY_TIMEOUT 60)
endforeach()

# The stress driver as a user runs it: every family must pass on 20000 configurations, with the
# comparison motions on 1 scale-ratio configuration in 4 (714 of them; the default, 1 in 128,
# is for runs of millions).
add_test(NAME StressCheck.TwentyThousandConfigurations
         COMMAND uam check --stress 20000 --seed 7 --comparison-every 4)
# --quiet silences the progress lines (which start "[stress]") and nothing else.
add_test(NAME StressCheck.QuietHasNoProgressLines COMMAND uam check --stress 100 --quiet)
set_tests_properties(StressCheck.QuietHasNoProgressLines PROPERTIES
  FAIL_REGULAR_EXPRESSION "\\[stress\\]" PASS_REGULAR_EXPRESSION "PASS: 0 failed checks")

# The property suite as a user runs it: its default set must pass.
add_test(NAME PropertySuite.DefaultRun COMMAND uam check --quiet)

# The README's main experiment, smaller: every part runs and every check passes.
add_test(NAME DefaultExperimentSet.RunsEveryPart
         COMMAND uam experiments --quiet --monte-carlo 2000 --check-configurations 5 --grid 40 30
                 --out ${CMAKE_CURRENT_BINARY_DIR}/default-set)
# The full default runs of the drivers take minutes under the sanitizers, whose build runs the
# same code through the small gtest cases instead (scripts/test-sanitizers.sh skips "long").
set_tests_properties(PropertySuite.DefaultRun DefaultExperimentSet.RunsEveryPart
                     StressCheck.TwentyThousandConfigurations PROPERTIES LABELS long)

# The installed package as a user consumes it: examples/ built against uam::uam from a prefix.
# (Not in the sanitized build: its instrumented libuam needs the sanitizer runtime, which a
# plain consumer does not link.)
if(NOT UAM_SANITIZE AND NOT UAM_BUILD_FUZZERS)
  add_test(NAME Package.ExamplesBuildAgainstTheInstalledPackage
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Package.ExamplesBuildAgainstTheInstalledPackage PROPERTIES
    PASS_REGULAR_EXPRESSION "largest miss of Pm at t = 1/2")
endif()

# The API reference of the public headers builds without a warning (docs/api/Doxyfile.in).
add_test(NAME Docs.ApiReferenceBuildsWithoutWarnings COMMAND ${UAM_DOXYGEN} ${PROJECT_BINARY_DIR}/Doxyfile)

# The doors (`uam eval`, the viewer, Python) reach the engine through the public API only.
add_test(NAME Package.DoorsIncludeOnlyThePublicApi
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_door_includes.sh ${PROJECT_SOURCE_DIR})

# The public API alone: <uam/...> headers only, linked against uam::uam only.
add_executable(uam_public_api_tests test_engine.cpp test_public_api.cpp)
target_link_libraries(uam_public_api_tests PRIVATE uam::uam GTest::gtest_main uam_warnings)
gtest_discover_tests(uam_public_api_tests DISCOVERY_TIMEOUT 60)

# The Python module against `uam eval` (tests/python), with Debian's pytest and NumPy.
if(TARGET uam_python)
  execute_process(COMMAND ${UAM_PYTHON_EXECUTABLE} -c "import pytest, numpy, matplotlib"
                  RESULT_VARIABLE uam_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(NOT uam_python_test_modules EQUAL 0)
    message(FATAL_ERROR "uam: the Python tests need python3-pytest, python3-numpy and python3-matplotlib "
                        "(or run scripts/install-deps.sh)")
  endif()
  add_test(NAME Python.ModuleAgreesWithUamEval
           COMMAND ${UAM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.ModuleAgreesWithUamEval PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;UAM_BINARY=$<TARGET_FILE:uam>;UAM_GOLDEN=${UAM_GOLDEN_DIR}")
  add_test(NAME Python.NotebookExampleWritesItsFigure
           COMMAND ${UAM_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/notebook.py
                   ${CMAKE_CURRENT_BINARY_DIR}/notebook.png)
  set_tests_properties(Python.NotebookExampleWritesItsFigure PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
