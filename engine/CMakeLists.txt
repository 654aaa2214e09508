add_library(bm_engine STATIC
  anatomy.cpp
  bone_names.cpp
  builder/bone_shapes.cpp
  builder/build_animal.cpp
  builder/connections.cpp
  builder/quad_kit.cpp
  builder/quad_kit_holes.cpp
  builder/quad_kit_mirror.cpp
  builder/skeleton.cpp
  builder/skin.cpp
  document.cpp
  mesh.cpp
  mesh_checks.cpp
  part.cpp
  validate.cpp
)
target_include_directories(bm_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_engine PUBLIC glm::glm PRIVATE OpenMeshCore embree Threads::Threads)
target_compile_definitions(bm_engine PUBLIC GLM_ENABLE_EXPERIMENTAL)
