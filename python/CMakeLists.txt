# The Python module `uam` (pybind11): built into build/python, installed into the Debian
# interpreter's dist-packages. Debian's /usr/bin/python3 is preferred over one earlier on PATH
# (e.g. pyenv's), since python3-numpy and python3-pytest are installed for it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
uam_require(Python_FOUND python3-dev)
# The interpreter the module is built for, for its tests (tests/CMakeLists.txt).
set(UAM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
uam_require(pybind11_FOUND pybind11-dev)

pybind11_add_module(uam_python MODULE uam_python.cpp)
set_target_properties(uam_python PROPERTIES OUTPUT_NAME uam
                                            LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# The public API alone (tests/CMakeLists.txt checks its includes).
target_link_libraries(uam_python PRIVATE uam::uam uam_warnings)

set(UAM_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
    CACHE PATH "Where `cmake --install` puts the Python module, relative to the prefix (Debian: /usr)")
install(TARGETS uam_python LIBRARY DESTINATION ${UAM_PYTHON_INSTALL_DIR})
# The type stubs beside the module (PEP 561: IDEs and mypy read uam.pyi next to uam.*.so), in
# the build tree too, so that tests/python checks them against the module it imports.
configure_file(uam.pyi ${PROJECT_BINARY_DIR}/python/uam.pyi COPYONLY)
install(FILES uam.pyi DESTINATION ${UAM_PYTHON_INSTALL_DIR})
