add_library(bm_engine STATIC
  advice/balance.cpp
  advice/bone_load.cpp
  advice/plausibility.cpp
  advice/symmetry.cpp
  anatomy.cpp
  bone_names.cpp
  convex_hull.cpp
  quad/quad_kit.cpp
  quad/quad_kit_holes.cpp
  quad/quad_kit_mirror.cpp
  document.cpp
  mesh.cpp
  mesh_checks.cpp
  part.cpp
  text.cpp
  query/mesh_query.cpp
  creature/creature_state.cpp
  creature/evaluate.cpp
  creature/extra_limbs.cpp
  creature/pairing.cpp
  creature/placement.cpp
  creature/proportions.cpp
  creature/size_match.cpp
  creature/stand.cpp
  rig/bone_frame.cpp
  rig/joint_names.cpp
  rig/joints.cpp
  rig/pose.cpp
  rig/pose_presets.cpp
  rig/pose_clearance.cpp
  rig/skin_weights.cpp
  rig/skinning.cpp
  rules/allometry.cpp
  rules/bone_plan.cpp
  rules/connect_bones.cpp
  rules/connection_joints.cpp
  rules/cross_section.cpp
  rules/extra_shoulder.cpp
  rules/second_trunk.cpp
  rules/follow_rules.cpp
  rules/frames.cpp
  rules/limb_length.cpp
  rules/limb_stretch.cpp
  rules/manus_pes.cpp
  rules/pelvis_stretch.cpp
  rules/rib_stretch.cpp
  rules/sagittal_shift.cpp
  rules/spine_curve.cpp
  rules/spine_length.cpp
  rules/vertebra_curve.cpp
  skin/axis_warp.cpp
  skin/creature_surface.cpp
  skin/cut_rings.cpp
  skin/enclose_bones.cpp
  skin/inside_cache.cpp
  skin/extrude.cpp
  skin/limb_socket.cpp
  skin/trunk_socket.cpp
  skin/merge.cpp
  skin/seam.cpp
  skin/skin_follow.cpp
  skin/skin_graph.cpp
  skin/skin_stage.cpp
  skin/smooth.cpp
  skin/transition_band.cpp
  skin/subdivide.cpp
  skin/limit_surface.cpp
  skin/export_surface.cpp
  skin/uv_cut.cpp
  skin/uv_flatten.cpp
  skin/uv_pack.cpp
  skin/uv_unwrap.cpp
  validate.cpp
)
target_include_directories(bm_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_engine PUBLIC glm::glm PRIVATE OpenMeshCore Eigen3::Eigen embree TBB::tbb Threads::Threads)
target_compile_definitions(bm_engine PUBLIC GLM_ENABLE_EXPERIMENTAL)

# The animal builder (specimen.json -> a library animal), for `beastmaster build-animals` and its
# tests only: the runtime engine (evaluation, rules, skin stage) does not link it.
add_library(bm_builder STATIC
  builder/bone_shapes.cpp
  builder/build_animal.cpp
  builder/connections.cpp
  builder/skeleton.cpp
  builder/skin.cpp
  builder/skin_density.cpp
  builder/skin_digits.cpp
  builder/skin_enclose.cpp
  builder/skin_features.cpp
  builder/skin_head.cpp
  builder/skin_limb_form.cpp
  builder/skin_membrane.cpp
  builder/skin_membrane_form.cpp
  builder/skin_wing.cpp
)
target_link_libraries(bm_builder PUBLIC bm_engine)

# Importing a rigged model as a library animal (issue 16, `beastmaster import`): cuts its skin
# into parts and generates its bones with the builder's shapes and connections.
add_library(bm_import STATIC
  import/cut_parts.cpp
  import/face_labels.cpp
  import/import_animal.cpp
  import/import_bones.cpp
  import/joint_map.cpp
  import/quadrangulate.cpp
)
target_link_libraries(bm_import PUBLIC bm_builder bm_engine)
