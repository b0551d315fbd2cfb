# vine_render: everything that sees GL. Nothing outside sim/render/ includes
# a GL, OSMesa or EGL header; callers use renderer.h, camera.h,
# render_scene.h, png_writer.h, video.h, figure.h and footprint.h. GL entry points are fetched at run
# time from the context (gl_api.h), so OSMesa and EGL can share one binary.
# figure.h composes labelled panels; footprint.h gives plan-view outlines.
set(VINE_RENDER_SOURCES
  bitmap_font.cpp
  camera.cpp
  figure.cpp
  footprint.cpp
  gl_renderer.cpp
  image.cpp
  offscreen_context.cpp
  png_writer.cpp
  scene_mesh.cpp
  video.cpp
)
# The surfaceless-EGL backend (the forward path: Mesa removed OSMesa in
# 25.1) is built when pkg-config finds egl (Debian: libegl-dev).
pkg_check_modules(VINE_EGL QUIET IMPORTED_TARGET egl)
if(VINE_EGL_FOUND)
  list(APPEND VINE_RENDER_SOURCES egl_context.cpp)
else()
  list(APPEND VINE_RENDER_SOURCES egl_missing.cpp)
endif()
add_library(vine_render STATIC ${VINE_RENDER_SOURCES})
target_include_directories(vine_render PUBLIC ${PROJECT_SOURCE_DIR})
# Eigen is public: render_scene.h and camera.h use its vector types, as the
# scene layer does.
target_link_libraries(vine_render
  PUBLIC vinesim::dep_eigen
  PRIVATE vinesim::options vinesim::dep_osmesa PNG::PNG Threads::Threads fmt::fmt)
if(VINE_EGL_FOUND)
  target_link_libraries(vine_render PRIVATE PkgConfig::VINE_EGL)
endif()
