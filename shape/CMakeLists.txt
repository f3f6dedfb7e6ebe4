# Shapes carried by motions (include/uam/shape.hpp): SVG paths (pugixml), OBJ meshes
# (tinyobjloader) and PLY meshes (assimp) in world coordinates, carried by a motion's frames. Installed with the engine:
# uam::shape.
find_package(pugixml QUIET)
uam_require(pugixml_FOUND libpugixml-dev)
find_package(tinyobjloader QUIET)
uam_require(tinyobjloader_FOUND libtinyobjloader-dev)
find_package(assimp QUIET)
uam_require(assimp_FOUND libassimp-dev)

add_library(uam_shape shape.cpp svg_reader.cpp obj_reader.cpp ply_reader.cpp)
add_library(uam::shape ALIAS uam_shape)
target_include_directories(uam_shape PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_shape PUBLIC uam::engine
                                PRIVATE pugixml::pugixml tinyobjloader::tinyobjloader_double assimp::assimp
                                        $<BUILD_INTERFACE:uam_warnings>)
set_target_properties(uam_shape PROPERTIES EXPORT_NAME shape)
