# Shapes carried by motions (shape.hpp): SVG paths (pugixml) and OBJ meshes (tinyobjloader)
# in world coordinates, carried by a motion's frames.
find_package(pugixml QUIET)
uam_require(pugixml_FOUND libpugixml-dev)
find_package(tinyobjloader QUIET)
uam_require(tinyobjloader_FOUND libtinyobjloader-dev)

add_library(uam_shape shape.cpp svg_reader.cpp obj_reader.cpp)
target_include_directories(uam_shape PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_shape PUBLIC uam::engine
                                PRIVATE pugixml::pugixml tinyobjloader::tinyobjloader_double
                                        uam_warnings)
