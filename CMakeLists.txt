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
option(BM_WERROR "Treat warnings as errors (scripts/build.sh turns it on when CI=true)" OFF)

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
if(BM_WERROR)
  add_compile_options(-Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 false positives at -O2 inside library code inlined into ours (OpenMesh's property
    # vectors, std::vector assigned from an initializer list): still printed, not fatal.
    add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=nonnull)
  endif()
endif()

# Targets are the layers; the arrow only points down: app -> render, io -> engine.
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(app)

if(BM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
