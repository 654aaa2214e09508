find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

# One test executable per layer; files mirror the source tree. Each carries a CTest label (its
# layer), so the sanitizer build (CMakePresets.json) runs the executables it builds and no others.
add_executable(test_engine
  engine/test_anatomy.cpp
  engine/test_bone_names.cpp
  engine/query/test_mesh_query.cpp
  engine/rules/test_allometry.cpp
  engine/rules/test_frames.cpp
  engine/rules/synthetic.cpp
  engine/rules/test_limb_stretch.cpp
  engine/rules/test_vertebra_curve.cpp
  engine/test_mesh_checks.cpp
  engine/quad/test_quad_kit.cpp
  engine/skin/test_extrude.cpp
  engine/skin/test_cut_rings.cpp
  engine/skin/test_merge.cpp
  engine/skin/test_seam.cpp
  engine/skin/test_transition_band.cpp
  engine/skin/test_skin_follow.cpp
  engine/skin/test_smooth.cpp
  engine/skin/test_inside_cache.cpp
  engine/skin/test_subdivide.cpp
  engine/skin/test_limit_surface.cpp
  engine/skin/test_uv_unwrap.cpp
  engine/test_validate.cpp
  engine/creature/test_pairing.cpp
  engine/rig/test_skin_weights.cpp
)
target_link_libraries(test_engine PRIVATE bm_engine bm_test_fixtures Catch2::Catch2WithMain)
target_link_libraries(test_engine PRIVATE TBB::tbb)  # skin tests pin the thread count
catch_discover_tests(test_engine PROPERTIES LABELS engine)

# render: headless EGL; BM_RENDER_TEST_OUT=DIR keeps the pictures for a person to look at.
add_executable(test_render
  render/fixtures.cpp
  render/test_camera.cpp
  render/test_scene_renderer.cpp
  render/test_render_command.cpp
  render/test_pictures.cpp
  render/test_view_target.cpp
)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR})
# test_pictures draws the example creatures: io loads them.
target_link_libraries(test_render PRIVATE bm_render bm_io bm_engine PkgConfig::EPOXY PkgConfig::STB Catch2::Catch2WithMain)
# test_render_command runs the built `beastmaster render` on tests/data.
add_dependencies(test_render beastmaster)
target_compile_definitions(test_render PRIVATE
  BM_BEASTMASTER_EXE="$<TARGET_FILE:beastmaster>" BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BM_ANIMALS_DIR="${PROJECT_SOURCE_DIR}/assets/animals" BM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
catch_discover_tests(test_render PROPERTIES LABELS render)

# app: the command layer and navigation, headless (window tests run under Xvfb via test.sh).
add_executable(test_app
  app/test_navigation.cpp
  app/test_commands.cpp
  app/test_files.cpp
  app/test_gizmo.cpp
  app/test_export.cpp
  app/test_newcomer.cpp
  app/test_cache_truth.cpp
  app/test_size_match.cpp
  app/test_extra_pair.cpp
  app/test_pose_commands.cpp
  app/test_second_trunk_model.cpp
)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_app PRIVATE BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(test_app PRIVATE bm_editor_model Catch2::Catch2WithMain)
catch_discover_tests(test_app PROPERTIES LABELS app)
# The desktop file dialogs (app/platform): command lines, child processes, the fallback order,
# the documents folder; the portal's messages against a fake portal on a private session bus
# (GLib's D-Bus in Debian's python3-gi, so /usr/bin/python3), and a bus with no portal.
add_executable(test_file_dialogs app/test_file_dialogs.cpp app/test_portal_dialog.cpp)
target_include_directories(test_file_dialogs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_file_dialogs PRIVATE bm_platform nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
catch_discover_tests(test_file_dialogs PROPERTIES LABELS app)
add_test(NAME portal_dialogs COMMAND dbus-run-session -- /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/fake_portal.py
  $<TARGET_FILE:test_file_dialogs> "[portal]")
add_test(NAME portal_absent COMMAND dbus-run-session -- $<TARGET_FILE:test_file_dialogs> "[noportal]")
set_tests_properties(portal_dialogs portal_absent PROPERTIES LABELS app TIMEOUT 60)
# The real window, driven by xdotool (needs DISPLAY: ./test.sh runs ctest under xvfb-run; the
# script fails with a clear message without one). It leaves the window screenshot in gui_out/.
add_test(NAME gui_editor COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_out)
# Alone: under load its xdotool waits time out (seen at a load average of 8).
set_tests_properties(gui_editor PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
# A wing pair added to a whole dog in the window (issue 13 item 4).
add_test(NAME gui_wings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_wings_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_wings_out)
set_tests_properties(gui_wings PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
# Pose mode (issue 14 item 4): a one-click pose, undo and redo, a joint turned by the gizmo, saved and reopened.
add_test(NAME gui_pose COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_pose_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_pose_out)
set_tests_properties(gui_pose PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
add_test(NAME gui_centaur COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_centaur_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_centaur_out)
set_tests_properties(gui_centaur PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
# Length per part with the slider in the window (issue 13 item 2): undo, save, reopen.
add_test(NAME gui_proportions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_proportions_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_proportions_out)
set_tests_properties(gui_proportions PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
# The desktop's file dialog from the window: no portal on the bus, so the real zenity.
add_test(NAME gui_native_dialogs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_native_dialogs_test.sh
  $<TARGET_FILE:beastmaster> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_native_out)
set_tests_properties(gui_native_dialogs PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
add_test(NAME gui_import COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/gui_import_test.sh $<TARGET_FILE:beastmaster>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_import_out)
set_tests_properties(gui_import PROPERTIES LABELS gui TIMEOUT 180 RUN_SERIAL TRUE)
# /app-gui

# io: library loading, validation and writing. fixture_box (tests/data) is the test animal;
# make_fixture regenerates the committed copy in tests/data/animals/fixture_box (test-only tool).
add_library(bm_test_fixtures STATIC data/fixture_box.cpp)
target_include_directories(bm_test_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_test_fixtures PUBLIC bm_engine)
add_executable(make_fixture data/make_fixture.cpp)
target_link_libraries(make_fixture PRIVATE bm_test_fixtures bm_io nlohmann_json::nlohmann_json)
add_executable(test_io
  io/test_part_files.cpp
  io/test_library.cpp
  io/test_malformed.cpp
  io/test_document_io.cpp
  io/test_report_json.cpp
  io/test_skeleton_gltf.cpp
  io/test_rig_gltf.cpp
  io/test_export.cpp
  io/test_settings_io.cpp
  io/test_writes.cpp
  io/test_format_limits.cpp
)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_io PRIVATE BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(test_io PRIVATE bm_test_fixtures bm_io bm_engine nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(test_io PRIVATE BM_TEST_TOOLS="${CMAKE_CURRENT_SOURCE_DIR}/tools")  # export tests: glTF validator
target_link_libraries(test_io PRIVATE TinyGLTF::TinyGLTF)  # export tests read the glb back
catch_discover_tests(test_io PROPERTIES LABELS io)

# cli: the beastmaster commands end to end, registered with CTest. tests/app/cli_check.cmake runs
# one command and checks its exit code, its output and which files it wrote or left alone.
# BEASTMASTER_LIBRARY keeps the default library on tests/data (fast, and the same everywhere).
set(BM_CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(BM_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
function(bm_cli_test name)
  cmake_parse_arguments(T "STDERR_ONE_LINE" "CODE;STDOUT_REGEX;STDERR_REGEX;LIBRARY"
                        "ARGS;MAKES;NOT_MAKES;COPIES;UNCHANGED;FIFOS;NO_TEMPORARIES" ${ARGN})
  set(defs "-DEXE=$<TARGET_FILE:beastmaster>" "-DCODE=${T_CODE}")
  foreach(list ARGS MAKES NOT_MAKES COPIES UNCHANGED FIFOS NO_TEMPORARIES)
    string(JOIN "|" joined ${T_${list}})
    list(APPEND defs "-D${list}=${joined}")
  endforeach()
  if(DEFINED T_STDOUT_REGEX)
    list(APPEND defs "-DSTDOUT_REGEX=${T_STDOUT_REGEX}")
  endif()
  if(DEFINED T_STDERR_REGEX)
    list(APPEND defs "-DSTDERR_REGEX=${T_STDERR_REGEX}")
  endif()
  if(T_STDERR_ONE_LINE)
    list(APPEND defs "-DSTDERR_ONE_LINE=ON")
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_check.cmake)
  if(NOT DEFINED T_LIBRARY)
    set(T_LIBRARY ${BM_CLI_DATA}/animals)
  endif()
  set_tests_properties(cli_${name} PROPERTIES LABELS cli ENVIRONMENT "BEASTMASTER_LIBRARY=${T_LIBRARY}")
endfunction()

# One grammar (issue 15): every subcommand explains itself with --help, and an unknown option is
# named together with the command.
foreach(cmd validate animals render assemble new build-animals import)
  bm_cli_test(${cmd}_help CODE 0 ARGS ${cmd} --help STDOUT_REGEX "^usage: beastmaster ${cmd} ")
  bm_cli_test(${cmd}_unknown_option CODE 2 ARGS ${cmd} --no-such-option
              STDERR_REGEX "^beastmaster ${cmd}: unknown option '--no-such-option' .*beastmaster ${cmd} --help" STDERR_ONE_LINE)
endforeach()
bm_cli_test(help_on_a_command CODE 0 ARGS help render STDOUT_REGEX "^usage: beastmaster render ")
bm_cli_test(version_command CODE 0 ARGS version STDOUT_REGEX "^beastmaster [0-9]+\\.[0-9]+")
bm_cli_test(version_option CODE 0 ARGS --version STDOUT_REGEX "^beastmaster [0-9]+\\.[0-9]+")
bm_cli_test(validate_fixture CODE 0 ARGS validate ${BM_CLI_DATA}/animals/fixture_box
  STDOUT_REGEX "fixture_box \\(.*\\): OK\n.*1 animal\\(s\\) checked: 1 OK, 0 invalid; 0 error")
# Each malformed folder (written by make_fixture --malformed) names its file and field.
foreach(c IN ITEMS
    "wrong_border_count|Tail\\.json: borders\\.Abdomen: 15 vertices; a AbdomenTail border has 16"
    "bad_index|Tail\\.json: borders\\.Abdomen\\[2\\]: vertex 9999 out of range"
    "truncated_glb|Tail\\.glb: header\\.length: file is truncated"
    "buffer_uri_outside|Tail\\.gltf: buffers\\[0\\]\\.uri: .*leaves the animal's folder"
    "unknown_version|animal\\.json: version: version 2 is newer than this build understands"
    "misnamed_bone|Tail\\.json: bones\\.Caudal1: .*expected 'Caudal01'")
  string(FIND "${c}" "|" bar)
  string(SUBSTRING "${c}" 0 ${bar} case)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${c}" ${bar} -1 says)
  bm_cli_test(validate_malformed_${case} CODE 1 ARGS validate ${BM_CLI_DATA}/malformed/${case}
    STDOUT_REGEX "INVALID\n  [^\n]*/malformed/${case}/${says}")
endforeach()
bm_cli_test(animals_lists_fixture CODE 0 ARGS animals ${BM_CLI_DATA}/animals
  STDOUT_REGEX "\nfixture_box +Fixture box +digitigrade +17/17\n")
bm_cli_test(render_fixture CODE 0 ARGS render ${BM_CLI_DATA}/animals/fixture_box --png ${BM_CLI_OUT}/fixture.png
  --size 160x120 MAKES ${BM_CLI_OUT}/fixture.png STDOUT_REGEX "wrote .*fixture\\.png \\(160x120")
bm_cli_test(render_document_evaluated CODE 0
  ARGS render ${BM_CLI_DATA}/documents/small_creature.beast.json --png ${BM_CLI_OUT}/creature.png --size 160x120
  MAKES ${BM_CLI_OUT}/creature.png STDERR_REGEX "^$")
bm_cli_test(assemble_small_creature CODE 0
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --skeleton ${BM_CLI_OUT}/small.glb
       --report ${BM_CLI_OUT}/small.report.json --png ${BM_CLI_OUT}/small.png --size 160x120 --view side
  MAKES ${BM_CLI_OUT}/small.glb ${BM_CLI_OUT}/small.report.json ${BM_CLI_OUT}/small.png
  STDOUT_REGEX "5 part\\(s\\), 4 connection\\(s\\).*\n  Neck \\(fixture_box\\) -> Chest \\(fixture_box\\): rules 3 [^\n]*vertebrae \\+[1-9].*wrote .*small\\.glb \\(19 bones in 5 parts\\)")
# Bad documents: one line naming the file and the entry, exit 1, no output written.
foreach(c IN ITEMS
    "bad_slot|bad_slot\\.beast\\.json: parts\\[1\\]\\.slot: 'Wing' is not a slot name"
    "bad_animal|bad_animal\\.beast\\.json: parts\\[1\\]\\.animal: unknown animal 'unicorn'"
    "bad_connection|bad_connection\\.beast\\.json: connections\\[0\\]: Head -> Chest"
    "bad_json|bad_json\\.beast\\.json: not valid JSON"
    "no_such|no_such\\.beast\\.json: no such file")
  string(FIND "${c}" "|" bar)
  string(SUBSTRING "${c}" 0 ${bar} case)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${c}" ${bar} -1 says)
  bm_cli_test(assemble_${case} CODE 1
    ARGS assemble ${BM_CLI_DATA}/documents/${case}.beast.json --skeleton ${BM_CLI_OUT}/${case}.glb
         --report ${BM_CLI_OUT}/${case}.json --png ${BM_CLI_OUT}/${case}.png
    NOT_MAKES ${BM_CLI_OUT}/${case}.glb ${BM_CLI_OUT}/${case}.json ${BM_CLI_OUT}/${case}.png
    STDERR_REGEX "^beastmaster assemble: [^\n]*${says}" STDERR_ONE_LINE)
endforeach()
# Issue 13 item 4: a dog with an eagle's wing pair on its back (a version 2 document the editor
# saved) assembles on the shipped animals, every joint holding, and exports.
bm_cli_test(assemble_winged_dog CODE 0 LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals
  ARGS assemble ${BM_CLI_DATA}/documents/winged_dog.beast.json --obj ${BM_CLI_OUT}/winged/dog.obj
       --stl ${BM_CLI_OUT}/winged/dog.stl --skeleton ${BM_CLI_OUT}/winged/dog.glb
  MAKES ${BM_CLI_OUT}/winged/dog.obj ${BM_CLI_OUT}/winged/dog.stl ${BM_CLI_OUT}/winged/dog.glb
  STDOUT_REGEX "23 part\\(s\\), 22 connection\\(s\\).*LtUpperArm#2 \\(eagle\\) -> Chest \\(dog\\): rules 6 ribs to scapula, 1 limb bone.*joints: 122 of 122 hold.*wrote [^\n]*dog\\.glb \\([0-9]+ bones in 23 parts\\)")
bm_cli_test(assemble_usage CODE 2 ARGS assemble --skeleton STDERR_REGEX "^beastmaster assemble: --skeleton needs" STDERR_ONE_LINE)
bm_cli_test(assemble_bad_up_axis CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --stl ${BM_CLI_OUT}/up.stl --up x
            STDERR_REGEX "^beastmaster assemble: --up 'x': expected y or z" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/up.stl)
bm_cli_test(assemble_normals_without_obj CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --normals --glb ${BM_CLI_OUT}/n.glb
            STDERR_REGEX "^beastmaster assemble: --normals needs --obj OUT.obj" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/n.glb)
bm_cli_test(assemble_smooth_mesh_past_limit CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --stl ${BM_CLI_OUT}/s4.stl --smooth-mesh 4
            STDERR_REGEX "^beastmaster assemble: --smooth-mesh '4': expected a number of levels from 0 to 3" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/s4.stl)
bm_cli_test(assemble_smooth_mesh_exports CODE 0
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --obj ${BM_CLI_OUT}/smooth/a.obj --normals
       --glb ${BM_CLI_OUT}/smooth/a.glb --merged --stl ${BM_CLI_OUT}/smooth/a.stl --smooth-mesh 2 --up z --units cm
  MAKES ${BM_CLI_OUT}/smooth/a.obj ${BM_CLI_OUT}/smooth/a.mtl ${BM_CLI_OUT}/smooth/a.glb ${BM_CLI_OUT}/smooth/a.stl
  STDOUT_REGEX "wrote [^\n]*a\\.obj \\(welded smooth surface, 2 level\\(s\\), quads, an object, group and material per part, UVs, normals; centimetres, \\+Z up")
# The rigged glb (issue 14): written with its options; the options alone, or a naming that does not
# exist, are usage errors that write nothing.
bm_cli_test(assemble_rig CODE 0
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --rig ${BM_CLI_OUT}/rig/a.glb --rig-names rigify
       --rig-bones --smooth-mesh 1
  STDOUT_REGEX "wrote [^(]*a\\.glb \\([0-9]+ joints with Rigify names, one skinned mesh \\(smooth surface, 1 level\\(s\\)\\)"
  MAKES ${BM_CLI_OUT}/rig/a.glb)
# Poses (issue 14 item 4): one-click poses over the document's, written posed; a pose that does
# not apply, a name that is no pose, and a pose for an animal folder are errors that write nothing.
bm_cli_test(assemble_posed CODE 0 LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals
  ARGS assemble ${PROJECT_SOURCE_DIR}/assets/examples/griffin.beast.json --pose walk,wings-folded
       --rig ${BM_CLI_OUT}/posed/g.glb --obj ${BM_CLI_OUT}/posed/g.obj --no-mtl
  STDOUT_REGEX "pose: [0-9]+ joints turned.*wrote [^(]*g\\.glb \\([0-9]+ joints, [0-9]+ posed, one skinned mesh"
  MAKES ${BM_CLI_OUT}/posed/g.glb ${BM_CLI_OUT}/posed/g.obj)
bm_cli_test(render_pose_not_offered CODE 1 LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals
  ARGS render ${PROJECT_SOURCE_DIR}/assets/examples/minotaur.beast.json --png ${BM_CLI_OUT}/m.png --pose rear-up
  STDERR_REGEX "^beastmaster render: [^\n]*minotaur\\.beast\\.json: --pose rear-up does not apply to this creature \\(its poses: walk, run\\)"
  STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/m.png)
bm_cli_test(render_pose_unknown CODE 2 ARGS render ${BM_CLI_DATA}/documents/small_creature.beast.json --png ${BM_CLI_OUT}/u.png --pose dance
  STDERR_REGEX "^beastmaster render: --pose 'dance': expected rest, or one or more of walk, run, rear-up, wings-spread, wings-folded"
  STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/u.png)
bm_cli_test(render_pose_animal_folder CODE 2 LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals
  ARGS render ${PROJECT_SOURCE_DIR}/assets/animals/dog --png ${BM_CLI_OUT}/d.png --pose walk
  STDERR_REGEX "^beastmaster render: --pose walk: an animal folder has no rig to pose" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/d.png)
bm_cli_test(assemble_rig_names_without_rig CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json
            --glb ${BM_CLI_OUT}/rn.glb --rig-names rigify
            STDERR_REGEX "^beastmaster assemble: --rig-names and --rig-bones need --rig OUT.glb" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/rn.glb)
bm_cli_test(assemble_rig_bad_names CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json
            --rig ${BM_CLI_OUT}/bad_rig.glb --rig-names maya
            STDERR_REGEX "^beastmaster assemble: --rig-names 'maya': expected default or rigify" STDERR_ONE_LINE NOT_MAKES ${BM_CLI_OUT}/bad_rig.glb)
bm_cli_test(assemble_units_without_mesh CODE 2 ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --units mm
            STDERR_REGEX "^beastmaster assemble: --up and --units set the frame of --obj and --stl" STDERR_ONE_LINE)

# Issue 11. What validates evaluates: a huge coordinate is refused by the loader (it aborted in
# Embree), and a document at every placement limit assembles.
bm_cli_test(assemble_huge_translate_refused CODE 1
  ARGS assemble ${BM_CLI_DATA}/documents/huge_translate.beast.json --skeleton ${BM_CLI_OUT}/huge.glb
  NOT_MAKES ${BM_CLI_OUT}/huge.glb
  STDERR_REGEX "huge_translate\\.beast\\.json: parts\\[1\\]\\.translate\\[0\\]: 1e\\+20 metres; expected at most 1000" STDERR_ONE_LINE)
bm_cli_test(validate_huge_translate_refused CODE 1 ARGS validate ${BM_CLI_DATA}/documents/huge_translate.beast.json
  STDOUT_REGEX "huge_translate\\.beast\\.json: INVALID\n  [^\n]*parts\\[1\\]\\.translate\\[0\\]")
bm_cli_test(assemble_at_placement_limits CODE 0
  ARGS assemble ${BM_CLI_DATA}/documents/at_limits.beast.json --skeleton ${BM_CLI_OUT}/limits.glb
       --report ${BM_CLI_OUT}/limits.json --stl ${BM_CLI_OUT}/limits.stl
  MAKES ${BM_CLI_OUT}/limits.glb ${BM_CLI_OUT}/limits.json ${BM_CLI_OUT}/limits.stl)
# Render sizes: each side at most 8192, at most 8192 x 4096 pixels.
bm_cli_test(render_size_side_past_limit CODE 2 ARGS render ${BM_CLI_DATA}/animals/fixture_box --png ${BM_CLI_OUT}/big.png
  --size 8193x8 NOT_MAKES ${BM_CLI_OUT}/big.png STDERR_REGEX "--size '8193x8': expected WIDTHxHEIGHT, each 1\\.\\.8192")
bm_cli_test(render_size_pixels_past_limit CODE 2 ARGS render ${BM_CLI_DATA}/animals/fixture_box --png ${BM_CLI_OUT}/big.png
  --size 8192x4097 NOT_MAKES ${BM_CLI_OUT}/big.png STDERR_REGEX "at most 33554432 in all")
bm_cli_test(render_size_side_at_limit CODE 0 ARGS render ${BM_CLI_DATA}/animals/fixture_box --png ${BM_CLI_OUT}/wide.png
  --size 8192x2 MAKES ${BM_CLI_OUT}/wide.png)
# Outputs that are inputs are refused, and nothing is touched (on copies: main destroyed them).
# Each test copies the fixture library and the small document into its own folder.
macro(bm_cli_copies dir)
  set(BM_CLI_COPY ${BM_CLI_OUT}/${dir})
  set(BM_CLI_COPIES ${BM_CLI_DATA}/animals>${BM_CLI_COPY}/animals
      ${BM_CLI_DATA}/documents/small_creature.beast.json>${BM_CLI_COPY}/documents/small.beast.json)
endmacro()
bm_cli_copies(copy_render_doc)
bm_cli_test(render_png_onto_its_document_refused CODE 1 COPIES ${BM_CLI_COPIES}
  ARGS render ${BM_CLI_COPY}/documents/small.beast.json --png ${BM_CLI_COPY}/documents/small.beast.json --size 16x16
  UNCHANGED ${BM_CLI_COPY}/documents/small.beast.json STDERR_REGEX "small\\.beast\\.json: is the creature document" STDERR_ONE_LINE)
bm_cli_copies(copy_assemble_lib)
bm_cli_test(assemble_report_into_library_refused CODE 1 COPIES ${BM_CLI_COPIES}
  ARGS assemble ${BM_CLI_COPY}/documents/small.beast.json --skeleton ${BM_CLI_COPY}/lib.glb
       --report ${BM_CLI_COPY}/animals/fixture_box/Head.json
  UNCHANGED ${BM_CLI_COPY}/animals/fixture_box/Head.json NOT_MAKES ${BM_CLI_COPY}/lib.glb
  STDERR_REGEX "Head\\.json: is in the animal library folder" STDERR_ONE_LINE)
bm_cli_copies(copy_render_animal)
bm_cli_test(render_png_into_animal_folder_refused CODE 1 COPIES ${BM_CLI_COPIES}
  ARGS render ${BM_CLI_COPY}/animals/fixture_box --png ${BM_CLI_COPY}/animals/fixture_box/Head.glb --size 16x16
  UNCHANGED ${BM_CLI_COPY}/animals/fixture_box/Head.glb STDERR_REGEX "Head\\.glb: is in the animal folder being read")
# new: a document made as the editor makes one; bad parts and animals named, nothing written.
bm_cli_test(new_chimera CODE 0 ARGS new horse --set Head=eagle --set Forelimbs=eagle --set Tail=none
  --out ${BM_CLI_OUT}/new_chimera.beast.json --force MAKES ${BM_CLI_OUT}/new_chimera.beast.json
  LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals STDOUT_REGEX "new_chimera\\.beast\\.json: 16 parts, 15 connections\n$")
bm_cli_test(new_unknown_part CODE 2 ARGS new fixture_box --set Wing=fixture_two --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "'Wing' is no slot, limb part or limb pair" STDERR_ONE_LINE)
bm_cli_test(new_scaled_neck CODE 0 ARGS new human --set Head=bull --set Neck=bull --scale Neck=1.7
  --out ${BM_CLI_OUT}/new_scaled.beast.json --force MAKES ${BM_CLI_OUT}/new_scaled.beast.json
  LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals STDOUT_REGEX "new_scaled\\.beast\\.json: 16 parts, 15 connections\n$")
bm_cli_test(new_bad_scale CODE 2 ARGS new fixture_box --scale Neck=-1 --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "--scale Neck=-1: expected a factor above 0" STDERR_ONE_LINE)
bm_cli_test(new_long_neck CODE 0 ARGS new dog --length Neck=1.6 --thickness Thigh=1.3
  --out ${BM_CLI_OUT}/new_long_neck.beast.json --force MAKES ${BM_CLI_OUT}/new_long_neck.beast.json
  LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals STDOUT_REGEX "new_long_neck\\.beast\\.json: 17 parts, 16 connections\n$")
bm_cli_test(new_bad_length CODE 2 ARGS new fixture_box --length Neck=9 --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "--length Neck=9: expected a factor from 0.25 to 4" STDERR_ONE_LINE)
bm_cli_test(new_head_length CODE 2 ARGS new fixture_box --thickness Head=2 --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "--thickness Head=2: the skull never deforms" STDERR_ONE_LINE)
bm_cli_test(new_posed_wings CODE 0 ARGS new crocodile --set Wings=bat --pose LtUpperArm2_Humerus=40,0,20
  --pose RtUpperArm2_Humerus=40,0,-20 --out ${BM_CLI_OUT}/new_posed.beast.json --force MAKES ${BM_CLI_OUT}/new_posed.beast.json
  LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals STDOUT_REGEX "new_posed\\.beast\\.json: 23 parts, 22 connections\n$")
bm_cli_test(new_bad_pose CODE 2 ARGS new fixture_box --pose Neck_Atlas=40,0 --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "--pose 'Neck_Atlas=40,0': expected JOINT=X,Y,Z degrees" STDERR_ONE_LINE)
bm_cli_test(new_pose_unknown_joint CODE 1 ARGS new crocodile --pose LtUpperArm2_Humerus=40,0,0 --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json LIBRARY ${PROJECT_SOURCE_DIR}/assets/animals
  STDERR_REGEX "--pose LtUpperArm2_Humerus: the creature has no joint of that name" STDERR_ONE_LINE)
bm_cli_test(new_unknown_animal CODE 1 ARGS new fixture_box --set Head=unicorn --out ${BM_CLI_OUT}/new_bad.beast.json
  NOT_MAKES ${BM_CLI_OUT}/new_bad.beast.json STDERR_REGEX "--set Head=unicorn: .*unicorn" STDERR_ONE_LINE)
bm_cli_copies(copy_new)
bm_cli_test(new_into_library_refused CODE 1 COPIES ${BM_CLI_COPIES}
  ARGS new fixture_box --library ${BM_CLI_COPY}/animals --out ${BM_CLI_COPY}/animals/fixture_box/Head.json --force
  UNCHANGED ${BM_CLI_COPY}/animals/fixture_box/Head.json STDERR_REGEX "Head\\.json: is in the animal library folder")
bm_cli_copies(copy_new_exists)
bm_cli_test(new_keeps_an_existing_file CODE 1 COPIES ${BM_CLI_COPIES}
  ARGS new fixture_box --out ${BM_CLI_COPY}/documents/small.beast.json
  UNCHANGED ${BM_CLI_COPY}/documents/small.beast.json STDERR_REGEX "small\\.beast\\.json: exists; --force replaces it")
# All or nothing: a failing output (folder missing) is found before anything is written, so an
# existing output keeps its bytes and mode; and no temporary is left.
bm_cli_test(assemble_failing_output_writes_nothing CODE 1
  COPIES ${BM_CLI_DATA}/documents/bad_json.beast.json>${BM_CLI_OUT}/keep/a.obj
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --obj ${BM_CLI_OUT}/keep/a.obj
       --skeleton ${BM_CLI_OUT}/keep/a.glb --stl ${BM_CLI_OUT}/no_such_folder/a.stl
  UNCHANGED ${BM_CLI_OUT}/keep/a.obj NOT_MAKES ${BM_CLI_OUT}/keep/a.glb NO_TEMPORARIES ${BM_CLI_OUT}/keep
  STDERR_REGEX "no_such_folder/a\\.stl: folder '[^']*no_such_folder' does not exist" STDERR_ONE_LINE)
bm_cli_test(assemble_writes_all_outputs_without_temporaries CODE 0
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json --obj ${BM_CLI_OUT}/all/a.obj
       --skeleton ${BM_CLI_OUT}/all/a.glb --stl ${BM_CLI_OUT}/all/a.stl --report ${BM_CLI_OUT}/all/a.json
  MAKES ${BM_CLI_OUT}/all/a.obj ${BM_CLI_OUT}/all/a.glb ${BM_CLI_OUT}/all/a.stl ${BM_CLI_OUT}/all/a.json
  NO_TEMPORARIES ${BM_CLI_OUT}/all)
# Inputs: a library folder the document names must exist; a missing default one is a warning; a
# FIFO is not a missing file (and reading it would block).
bm_cli_test(assemble_missing_library_folder_refused CODE 1
  ARGS assemble ${BM_CLI_DATA}/documents/missing_library.beast.json
  STDERR_REGEX "missing_library\\.beast\\.json: library\\[1\\]: folder '[^']*no_such_folder' not found" STDERR_ONE_LINE)
bm_cli_test(assemble_missing_default_library_warns CODE 0 LIBRARY ${BM_CLI_DATA}/animals:${BM_CLI_OUT}/no_such_library
  ARGS assemble ${BM_CLI_DATA}/documents/small_creature.beast.json
  STDERR_REGEX "warning: library folder '[^']*no_such_library' \\(BEASTMASTER_LIBRARY\\) not found")
bm_cli_test(assemble_fifo_is_not_a_missing_file CODE 1 FIFOS ${BM_CLI_OUT}/fifo.beast.json
  ARGS assemble ${BM_CLI_OUT}/fifo.beast.json
  STDERR_REGEX "fifo\\.beast\\.json: is not a regular file \\(a FIFO" STDERR_ONE_LINE)

# Blender 3.4's own default importers read the griffin's OBJ, merged glb and STL (issue 15), in one
# Blender process (about 4 s).
add_test(NAME blender_imports_griffin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/blender_check.sh $<TARGET_FILE:beastmaster>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender_out)
set_tests_properties(blender_imports_griffin PROPERTIES LABELS cli TIMEOUT 120)

# The griffin's rigged glb (issue 14): valid under the Khronos validator without a warning, read by
# Blender 3.4 as one armature and one skinned mesh, and a turned left thigh moves the left leg
# alone (about 5 s).
add_test(NAME blender_poses_rigged_griffin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/blender_rig_check.sh $<TARGET_FILE:beastmaster>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender_rig_out)
set_tests_properties(blender_poses_rigged_griffin PROPERTIES LABELS cli TIMEOUT 120)

# The griffin's glb exports pass the Khronos validator without a warning and hold the OBJ's
# surface, UVs and normals.
add_test(NAME glb_exports_griffin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/glb_check.sh $<TARGET_FILE:beastmaster>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/glb_out)
set_tests_properties(glb_exports_griffin PROPERTIES LABELS cli TIMEOUT 120)

# cmake --install into a temporary prefix: the installed program finds its animals; the desktop
# entry and AppStream metadata pass their validators (tests/app/install_check.cmake).
add_test(NAME install_into_a_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_prefix
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/install_check.cmake)
set_tests_properties(install_into_a_prefix PROPERTIES LABELS cli)

# kill -9 at every point of the write phase of assemble, Save and autosave (issue 11): a child
# traced with ptrace is killed at system call stops spread over its writes (tests/app/write_killer.h).
add_executable(test_kill_writes app/test_kill_writes.cpp)
target_include_directories(test_kill_writes PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_kill_writes PRIVATE BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BM_BEASTMASTER_EXE="$<TARGET_FILE:beastmaster>")
target_link_libraries(test_kill_writes PRIVATE bm_editor_model Catch2::Catch2WithMain)
add_dependencies(test_kill_writes beastmaster)
catch_discover_tests(test_kill_writes PROPERTIES LABELS cli RUN_SERIAL TRUE)

# builder: the built-in animals from assets/animals/*/specimen.json (needs io to read them).
add_executable(test_builder
  engine/builder/test_build_animal.cpp
  engine/builder/test_limb_form.cpp
  io/test_specimen_io.cpp
)
target_include_directories(test_builder PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_builder PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(test_builder PRIVATE bm_builder bm_io bm_engine Catch2::Catch2WithMain)
catch_discover_tests(test_builder PROPERTIES LABELS builder)

# The bone rules on the shipped animals (reads assets/animals through io).
add_executable(test_rules_animals engine/rules/test_rules_on_animals.cpp engine/creature/test_joints_hold.cpp
  engine/creature/test_extra_limbs.cpp engine/creature/test_second_trunk.cpp engine/creature/test_proportions.cpp)
target_include_directories(test_rules_animals PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_rules_animals PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals"
  BM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
target_link_libraries(test_rules_animals PRIVATE bm_io bm_engine Catch2::Catch2WithMain)
target_sources(test_rules_animals PRIVATE engine/skin/test_subdivide_on_animals.cpp)  # a subdivided dog assembles
target_sources(test_rules_animals PRIVATE engine/skin/test_skin_on_animals.cpp)  # closed skins, bones under them, locality
target_sources(test_rules_animals PRIVATE engine/skin/test_uv_on_animals.cpp)  # the UV unwrap on whole creatures
target_sources(test_rules_animals PRIVATE engine/advice/test_plausibility.cpp)  # plausibility advice on the animals
target_sources(test_rules_animals PRIVATE engine/rig/test_rig_on_animals.cpp)  # joints, weights, skinning
target_sources(test_rules_animals PRIVATE engine/skin/test_mirror_evaluation.cpp)  # mirror symmetry, connected where it sits
target_sources(test_rules_animals PRIVATE engine/skin/test_band_on_animals.cpp)  # borders of different counts connect
target_sources(test_rules_animals PRIVATE engine/rig/test_pose.cpp)  # posing and the one-click poses
target_sources(test_rules_animals PRIVATE engine/rig/test_pose_presets.cpp)  # the one-click poses read as named
catch_discover_tests(test_rules_animals PROPERTIES LABELS rules_animals)

if(BM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# beastmaster import (issue 16): round trips through the rig export, a Rigify-named box creature,
# bad models; and the editor's import session (File > Import animal), which needs the same
# libraries.
add_executable(test_import io/test_import.cpp app/test_import_session.cpp ${PROJECT_SOURCE_DIR}/app/editor/model/import_session.cpp)
target_include_directories(test_import PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_import PRIVATE BM_ANIMALS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(test_import PRIVATE bm_import bm_io bm_engine TinyGLTF::TinyGLTF Catch2::Catch2WithMain Threads::Threads)
catch_discover_tests(test_import PROPERTIES LABELS import)  # release only: the sanitizer build does not build the builder
bm_cli_test(import_missing_model CODE 1 ARGS import no_such_model.glb --id newbeast --out ${CMAKE_CURRENT_BINARY_DIR}/import_out
            STDERR_REGEX "^beastmaster import: no_such_model.glb: no such file" STDERR_ONE_LINE
            NOT_MAKES ${CMAKE_CURRENT_BINARY_DIR}/import_out/newbeast)
bm_cli_test(import_bad_id CODE 2 ARGS import model.glb --id Bad/Id STDERR_REGEX "^beastmaster import: --id 'Bad/Id'" STDERR_ONE_LINE)
