add_library(bm_render STATIC
  camera.cpp
  gpu_mesh_cache.cpp
  ground.cpp
  headless_context.cpp
  line_art.cpp
  offscreen.cpp
  picture.cpp
  scene_renderer.cpp
  view_target.cpp
  text.cpp
  turnaround.cpp
)
target_include_directories(bm_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_render PUBLIC bm_engine PRIVATE PkgConfig::EPOXY PkgConfig::STB)
