# `uam animate`'s writers (docs/animate.md): a shape carried by a motion, sampled at uniform
# times, as an SVG animation, a binary glTF (tinygltf) or a video (ffmpeg, from cairo frames).
find_package(TinyGLTF QUIET)
uam_require(TinyGLTF_FOUND libtinygltf-dev)

add_library(uam_animate affine_trs.cpp animation.cpp gltf_animation.cpp svg_animation.cpp video.cpp
            write_animation.cpp)
target_include_directories(uam_animate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uam_animate PUBLIC uam_shape PRIVATE uam_plotting uam_io TinyGLTF::TinyGLTF uam_warnings)
add_library(uam::animate ALIAS uam_animate)
