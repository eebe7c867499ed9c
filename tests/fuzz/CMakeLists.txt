# libFuzzer targets (HOLDFAST_BUILD_FUZZERS, clang only): the top-level CMakeLists.txt
# instruments every target of the build; these link the libFuzzer driver. Run them with
# tests/fuzz/run.sh SECONDS [TARGET...].

# One target per model reader. The text and binary variants of PLY share the reader and differ
# in their seed corpus; stl_binary sets the triangle count from the size, so that every input
# reaches OpenMesh's binary reader (stl_text takes the raw bytes, count mismatches included).
set(HOLDFAST_FUZZ_MODEL_TARGETS polygon:xy off:off obj:obj ply_text:ply ply_binary:ply stl_text:stl
                                stl_binary:stl om:om)

function(holdfast_fuzz_target name)
  add_executable(fuzz_${name} ${ARGN})
  target_link_libraries(fuzz_${name} PRIVATE holdfast::core holdfast_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foreach(entry IN LISTS HOLDFAST_FUZZ_MODEL_TARGETS)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 extension)
  holdfast_fuzz_target(${name} fuzz_model.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE HOLDFAST_FUZZ_EXTENSION="${extension}")
endforeach()
target_compile_definitions(fuzz_stl_binary PRIVATE HOLDFAST_FUZZ_STL_COUNT_FROM_SIZE)

holdfast_fuzz_target(contacts fuzz_contacts.cpp)
holdfast_fuzz_target(candidates fuzz_candidates.cpp)
target_link_libraries(fuzz_candidates PRIVATE holdfast_app)
holdfast_fuzz_target(sweep_config fuzz_sweep_config.cpp)
target_link_libraries(fuzz_sweep_config PRIVATE holdfast::harness holdfast::solvers)
holdfast_fuzz_target(cli fuzz_cli.cpp)
target_link_libraries(fuzz_cli PRIVATE holdfast_app nlohmann_json::nlohmann_json)
target_compile_definitions(fuzz_cli PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
                                            HOLDFAST_BAD_INPUT_DIR="${PROJECT_SOURCE_DIR}/tests/bad-input")
