add_library(bm_io STATIC
  animal_file.cpp
  atomic_file.cpp
  document_io.cpp
  export_gltf.cpp
  export_frame.cpp
  export_obj.cpp
  export_stl.cpp
  font_file.cpp
  library.cpp
  part_gltf.cpp
  part_sidecar.cpp
  gltf_mesh.cpp
  png.cpp
  settings_io.cpp
  report_json.cpp
  skeleton_gltf.cpp
  rig_gltf.cpp
  import_gltf.cpp
  specimen_io.cpp
  problem.cpp
)
target_include_directories(bm_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_io PUBLIC bm_engine PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
