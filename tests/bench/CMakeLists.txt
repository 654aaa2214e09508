# Google Benchmark programs: not tests, not run by CTest. Build with -DBM_BUILD_BENCH=ON, run
# e.g. build/tests/bench/bench_connect; figures go to docs/performance.md.
find_package(benchmark REQUIRED)

add_executable(bench_connect bench_connect.cpp)
target_include_directories(bench_connect PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_connect PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(bench_connect PRIVATE bm_io bm_engine benchmark::benchmark)

add_executable(bench_skin bench_skin.cpp)
target_include_directories(bench_skin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_skin PRIVATE bm_engine benchmark::benchmark)

add_executable(bench_subdivide bench_subdivide.cpp)
target_include_directories(bench_subdivide PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_subdivide PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(bench_subdivide PRIVATE bm_io bm_engine benchmark::benchmark)

add_executable(bench_rig bench_rig.cpp)
target_include_directories(bench_rig PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_rig PRIVATE BM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets/animals")
target_link_libraries(bench_rig PRIVATE bm_io bm_engine benchmark::benchmark)
