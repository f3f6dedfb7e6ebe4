# `uam view`: the HTTP server and JSON API (cpp-httplib) and the page's files (assets/).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET GLOBAL cpp-httplib)
endif()
uam_require(HTTPLIB_FOUND libcpp-httplib-dev)

add_library(uam_viewer animation_download.cpp api.cpp connection_guard.cpp server.cpp)
target_include_directories(uam_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(uam_viewer PRIVATE UAM_SOURCE_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets")
# The public API alone (tests/CMakeLists.txt checks its includes).
target_link_libraries(uam_viewer PUBLIC uam::eval uam::shape uam::animate
                                 PRIVATE nlohmann_json::nlohmann_json PkgConfig::HTTPLIB uam_warnings)

install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uam/viewer)
