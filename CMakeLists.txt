cmake_minimum_required(VERSION 3.20)
project(uam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache when it is installed, never required (docs/building.md: what it saves on a rebuild).
option(UAM_CCACHE "Compile through ccache when it is installed" ON)
if(UAM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(UAM_CCACHE_PROGRAM ccache)
  if(UAM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${UAM_CCACHE_PROGRAM})
  endif()
endif()

option(UAM_WERROR "Treat warnings as errors" OFF)
option(UAM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(UAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAM_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(UAM_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/golden"
    CACHE PATH "Golden cases from the independent 50-digit implementation")

# A missing dependency stops configuration with the Debian package that provides it.
macro(uam_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "uam: missing dependency; install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
uam_require(Eigen3_FOUND libeigen3-dev)
find_package(nlohmann_json 3 QUIET)
uam_require(nlohmann_json_FOUND nlohmann-json3-dev)
find_package(CLI11 QUIET)
uam_require(CLI11_FOUND libcli11-dev)

add_library(uam_warnings INTERFACE)
target_compile_options(uam_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
if(UAM_WERROR)
  target_compile_options(uam_warnings INTERFACE -Werror)
endif()
if(UAM_SANITIZE OR UAM_BUILD_FUZZERS)
  # Every target, so that the instrumented code and the runtime agree; a finding aborts.
  set(uam_sanitizers address,undefined)
  if(UAM_BUILD_FUZZERS)
    set(uam_sanitizers fuzzer-no-link,address,undefined)
  endif()
  # -g1: line tables, all a report needs (full -g makes the instrumented build much slower).
  add_compile_options(-fsanitize=${uam_sanitizers} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# <uam/version.hpp>, generated from the project's version (installed with the public headers).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/uam/version.hpp @ONLY)
# Position-independent throughout: the installed static libraries and the Python module (a
# shared object) are made of the same objects (Debian's GCC builds PIE executables anyway).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(solver)
add_subdirectory(comparison)
add_subdirectory(reference)
add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(testing)
add_subdirectory(analysis)
add_subdirectory(engine)
add_subdirectory(eval)
add_subdirectory(plotting)
add_subdirectory(shape)
add_subdirectory(animate)
add_subdirectory(experiments)
add_subdirectory(viewer)
add_subdirectory(cli)
option(UAM_BUILD_PYTHON "Build the Python module (pybind11)" ON)
if(UAM_BUILD_PYTHON AND NOT UAM_SANITIZE AND NOT UAM_BUILD_FUZZERS)
  add_subdirectory(python)
endif()
option(UAM_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
if(UAM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# `cmake --install`: the public headers, the engine's libraries, the `uam` command and the CMake
# package (find_package(uam CONFIG) -> target uam::uam, the engine, which carries the libraries
# it is made of and its Eigen dependency; uam::eval adds the `uam eval` contract).
include(CMakePackageConfigHelpers)
# <uam/animate.hpp> stays out until its library can be: its writers need the project's cairo
# canvas and tinygltf, which the package does not carry (docs/animate.md, "The library").
install(DIRECTORY include/uam TYPE INCLUDE PATTERN animate.hpp EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/generated/uam/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/uam)
install(TARGETS uam_engine uam_eval uam_shape uam_solver uam_comparison uam_matfun uam_analysis
                uam_parallel uam_io
        EXPORT uamTargets ARCHIVE LIBRARY)
install(TARGETS uam RUNTIME)
install(EXPORT uamTargets NAMESPACE uam:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uam)
configure_package_config_file(cmake/uamConfig.cmake.in ${PROJECT_BINARY_DIR}/uamConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uam)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/uamConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/uamConfig.cmake ${PROJECT_BINARY_DIR}/uamConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uam)

# `cmake --build build --target api-docs`: the API reference of the public headers (Doxygen),
# into build/api-docs/html; any warning fails it (tests/CMakeLists.txt runs it as a test).
find_program(UAM_DOXYGEN doxygen)
uam_require(UAM_DOXYGEN doxygen)
configure_file(docs/api/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(api-docs COMMAND ${UAM_DOXYGEN} ${PROJECT_BINARY_DIR}/Doxyfile
                  COMMENT "API reference into ${PROJECT_BINARY_DIR}/api-docs/html" VERBATIM)

# `cpack -G DEB`: a Debian package of the same install tree.
set(CPACK_PACKAGE_NAME uam)
set(CPACK_PACKAGE_CONTACT "uam developers <uam@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Steady and uniformly accelerated affine motions in closed form")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev")
if(TARGET uam_python)  # the module in /usr/lib/python3/dist-packages
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3, python3-numpy")
endif()
include(CPack)

if(UAM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(UAM_BUILD_TESTS)
  find_package(GTest QUIET)
  uam_require(GTest_FOUND libgtest-dev)
  enable_testing()
  add_subdirectory(tests)
endif()
