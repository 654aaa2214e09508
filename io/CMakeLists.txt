add_library(bm_io STATIC
  atomic_file.cpp
  png.cpp
)
target_include_directories(bm_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_io PUBLIC bm_engine PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
