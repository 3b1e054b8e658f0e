# Offscreen rendering of a World through OSMesa (llvmpipe), fixed-function OpenGL.
add_library(envs_renderer camera.cpp view.cpp renderer.cpp)
target_link_libraries(envs_renderer PUBLIC envs_physics opencv_core opencv_imgproc PkgConfig::OSMESA)
