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
  builder/skin_digits.cpp
  builder/skin_enclose.cpp
  document.cpp
  mesh.cpp
  mesh_checks.cpp
  part.cpp
  query/mesh_query.cpp
  creature/creature_state.cpp
  creature/evaluate.cpp
  creature/pairing.cpp
  creature/placement.cpp
  rules/allometry.cpp
  rules/bone_plan.cpp
  rules/connect_bones.cpp
  rules/connection_joints.cpp
  rules/cross_section.cpp
  rules/follow_rules.cpp
  rules/frames.cpp
  rules/limb_stretch.cpp
  rules/manus_pes.cpp
  rules/spine_curve.cpp
  rules/vertebra_curve.cpp
  skin/creature_surface.cpp
  skin/enclose_bones.cpp
  skin/extrude.cpp
  skin/merge.cpp
  skin/seam.cpp
  skin/skin_follow.cpp
  skin/skin_graph.cpp
  skin/skin_stage.cpp
  skin/smooth.cpp
  skin/subdivide.cpp
  validate.cpp
)
target_include_directories(bm_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_engine PUBLIC glm::glm PRIVATE OpenMeshCore embree TBB::tbb Threads::Threads)
target_compile_definitions(bm_engine PUBLIC GLM_ENABLE_EXPERIMENTAL)
