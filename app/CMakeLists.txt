add_executable(beastmaster
  main.cpp
  cli/library_dirs.cpp
  editor/editor.cpp
  editor/navigation.cpp
  cli/validate.cpp
  cli/animals.cpp
  cli/render.cpp
  cli/assemble.cpp
  cli/creature_scene.cpp
  cli/build_animals.cpp
)
target_include_directories(beastmaster PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(beastmaster PRIVATE
  BM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BM_VERSION="${PROJECT_VERSION}")
target_link_libraries(beastmaster PRIVATE bm_render bm_io bm_engine glfw PkgConfig::IMGUI PkgConfig::EPOXY)
# The ImGui backend headers live beside the prebuilt library (toolchain.md).
target_include_directories(beastmaster PRIVATE /usr/include/imgui/backends)
