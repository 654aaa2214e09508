find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

# One test executable per layer; files mirror the source tree.
add_executable(test_engine
  engine/test_anatomy.cpp
  engine/test_bone_names.cpp
  engine/query/test_mesh_query.cpp
  engine/rules/test_allometry.cpp
  engine/rules/synthetic.cpp
  engine/rules/test_limb_stretch.cpp
  engine/rules/test_vertebra_curve.cpp
  engine/test_mesh_checks.cpp
  engine/builder/test_quad_kit.cpp
  engine/skin/test_extrude.cpp
  engine/skin/test_merge.cpp
  engine/skin/test_seam.cpp
  engine/skin/test_skin_follow.cpp
  engine/skin/test_smooth.cpp
  engine/test_validate.cpp
)
target_link_libraries(test_engine PRIVATE bm_engine bm_test_fixtures Catch2::Catch2WithMain)
target_link_libraries(test_engine PRIVATE TBB::tbb)  # skin tests pin the thread count
catch_discover_tests(test_engine)

# render: headless EGL; BM_RENDER_TEST_OUT=DIR keeps the pictures for a person to look at.
add_executable(test_render
  render/fixtures.cpp
  render/test_camera.cpp
  render/test_scene_renderer.cpp
  render/test_render_command.cpp
)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_render PRIVATE bm_render bm_engine PkgConfig::EPOXY PkgConfig::STB Catch2::Catch2WithMain)
# test_render_command runs the built `beastmaster render` on tests/data.
add_dependencies(test_render beastmaster)
target_compile_definitions(test_render PRIVATE
  BM_BEASTMASTER_EXE="$<TARGET_FILE:beastmaster>" BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(test_render)

# app: the command layer and navigation, headless (window tests run under Xvfb via test.sh).
add_executable(test_app
  app/test_navigation.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/navigation.cpp
)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_app PRIVATE bm_render bm_engine Catch2::Catch2WithMain)
catch_discover_tests(test_app)

# io: library loading, validation and writing. fixture_box (tests/data) is the test animal;
# make_fixture regenerates the committed copy in tests/data/animals/fixture_box (test-only tool).
add_library(bm_test_fixtures STATIC data/fixture_box.cpp)
target_include_directories(bm_test_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_test_fixtures PUBLIC bm_engine)
add_executable(make_fixture data/make_fixture.cpp)
target_link_libraries(make_fixture PRIVATE bm_test_fixtures bm_io)
add_executable(test_io
  io/test_part_files.cpp
  io/test_library.cpp
  io/test_malformed.cpp
  io/test_document_io.cpp
  io/test_report_json.cpp
  io/test_skeleton_gltf.cpp
  io/test_export.cpp
)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_io PRIVATE BM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(test_io PRIVATE bm_test_fixtures bm_io bm_engine nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(test_io PRIVATE BM_TEST_TOOLS="${CMAKE_CURRENT_SOURCE_DIR}/tools")  # export tests: glTF validator
target_link_libraries(test_io PRIVATE TinyGLTF::TinyGLTF)  # export tests read the glb back
catch_discover_tests(test_io)


# builder: the built-in animals from assets/animals/*/specimen.json (needs io to read them).
add_executable(test_builder
  engine/builder/test_build_animal.cpp
  io/test_specimen_io.cpp
)
target_include_directories(test_builder PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_builder PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(test_builder PRIVATE bm_io bm_engine Catch2::Catch2WithMain)
catch_discover_tests(test_builder)

# The bone rules on the shipped animals (reads assets/animals through io).
add_executable(test_rules_animals engine/rules/test_rules_on_animals.cpp)
target_include_directories(test_rules_animals PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_rules_animals PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(test_rules_animals PRIVATE bm_io bm_engine Catch2::Catch2WithMain)
catch_discover_tests(test_rules_animals)

if(BM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
