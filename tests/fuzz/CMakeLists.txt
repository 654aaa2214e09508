# libFuzzer targets for every loader and one end to end (docs/robustness.md). Built only with
# -DBM_FUZZ=ON and clang: `cmake --preset sanitize` (CMakePresets.json), or scripts/fuzz.sh.
enable_testing()
set(BM_FUZZ_TARGETS fuzz_document fuzz_sidecar fuzz_animal_file fuzz_specimen fuzz_part_gltf fuzz_evaluate
    fuzz_part_evaluate)
foreach(t IN LISTS BM_FUZZ_TARGETS)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE BM_FUZZ_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(${t} PRIVATE bm_io bm_engine)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS ${BM_FUZZ_TARGETS})

# Seed corpora from the shipped files, copied at configure time into seeds/<target>/ as
# <folder>_<file> (every animal has a Head.json), plus the committed regression inputs of
# tests/fuzz/regressions/<target>/ (minimized crashes and the extra seeds of tests/fuzz/seeds/).
set(slots "Head|Neck|Chest|Abdomen|Tail|(Lt|Rt)(UpperArm|Forearm|Manus|Thigh|LowerLeg|Pes)")
set(shipped ${PROJECT_SOURCE_DIR}/assets/animals ${PROJECT_SOURCE_DIR}/tests/data/animals
            ${PROJECT_SOURCE_DIR}/tests/data/malformed)
# A shipped file larger than max_bytes is left out: the big animals' parts slow every execution
# several times over and reach no loader code that the smaller ones (same writer) miss.
function(bm_fuzz_seeds target regex max_bytes)
  set(files)
  foreach(dir IN LISTS ARGN)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*)
    foreach(f IN LISTS found)
      get_filename_component(name ${f} NAME)
      file(SIZE ${f} bytes)
      if(name MATCHES "^(${regex})$" AND bytes LESS_EQUAL max_bytes)
        list(APPEND files ${f})
      endif()
    endforeach()
  endforeach()
  file(GLOB own CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  list(APPEND files ${own})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/seeds/${target})
  file(REMOVE_RECURSE ${out})
  set(copies)
  foreach(f IN LISTS files)
    get_filename_component(name ${f} NAME)
    get_filename_component(folder ${f} DIRECTORY)
    get_filename_component(folder ${folder} NAME)
    configure_file(${f} ${out}/${folder}_${name} COPYONLY)
    list(APPEND copies ${out}/${folder}_${name})
  endforeach()
  list(LENGTH copies n)
  if(n EQUAL 0)
    message(FATAL_ERROR "no seed files for ${target}")
  endif()
  # Every seed and regression input once, under the sanitizers: a crash found before stays fixed.
  add_test(NAME ${target}_replay COMMAND ${target} -runs=0 ${out})
  set_tests_properties(${target}_replay PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

set(documents ${PROJECT_SOURCE_DIR}/tests/data/documents ${PROJECT_SOURCE_DIR}/assets/examples
              ${CMAKE_CURRENT_SOURCE_DIR}/seeds/evaluate)
set(any 1000000000)  # no size limit: all of these files are small
bm_fuzz_seeds(fuzz_document ".*\\.beast\\.json" ${any} ${documents})
bm_fuzz_seeds(fuzz_evaluate ".*\\.beast\\.json" ${any} ${documents})
bm_fuzz_seeds(fuzz_sidecar "(${slots})\\.json" 8192 ${shipped})  # 124 of 175 files, every slot
bm_fuzz_seeds(fuzz_animal_file "animal\\.json" ${any} ${shipped})
bm_fuzz_seeds(fuzz_specimen "specimen\\.json" ${any} ${shipped})
bm_fuzz_seeds(fuzz_part_gltf "(${slots})\\.(glb|gltf)" 16384 ${shipped})  # 105 of 175 files, every slot
# The fixture animal's own parts: the creature they are evaluated in is made of them.
bm_fuzz_seeds(fuzz_part_evaluate "(${slots})\\.glb" ${any} ${PROJECT_SOURCE_DIR}/tests/data/animals/fixture_box)
