cmake_minimum_required(VERSION 3.20)
project(beastmaster VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BM_BUILD_TESTS "Build the tests" ON)
option(BM_BUILD_BENCH "Build the Google Benchmark programs (tests/bench)" OFF)

# Every dependency is a Debian package (docs/architecture.md); nothing is downloaded.
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Targets are the layers; the arrow only points down: app -> render, io -> engine.
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(app)

if(BM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
