# One GoogleTest file per unit (mirroring src/holdfast and solvers/), one executable.
include(GoogleTest)

set(HOLDFAST_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "Folder of the third-party test meshes (tests that need them skip when it is missing)")

add_executable(holdfast_tests
  test_support.cpp
  test_name_table.cpp
  test_settings.cpp
  test_result_json.cpp
  test_model.cpp
  test_model_io.cpp
  test_big_mesh.cpp
  test_open_surface.cpp
  test_region.cpp
  test_wrench.cpp
  test_min_norm_point.cpp
  test_quality.cpp
  test_inner_polytope.cpp
  test_linf_quality.cpp
  test_degenerate_geometry.cpp
  test_invariance.cpp
  test_element_graph.cpp
  test_sampling.cpp
  test_quality_parts.cpp
  test_farthest_point_reference.cpp
  test_termination.cpp
  test_swap.cpp
  test_exhaustive.cpp
  test_problem.cpp
  test_surface_walk.cpp
  test_polish.cpp
  test_anneal.cpp
  test_registry.cpp
  test_lp_check.cpp
  test_task_factor.cpp
  test_pictures.cpp
  test_pictures_3d.cpp
  test_report.cpp
  test_report_summary.cpp
  test_report_measures.cpp
  test_report_scale.cpp
  signal_run.cpp
  test_cli.cpp
  test_cli_interrupt.cpp
  test_json_schema.cpp
  test_bad_input.cpp
  test_harness.cpp
  test_api.cpp
  test_run_log.cpp
  test_parallel.cpp
  test_run_row.cpp
  test_sweep_case.cpp
  test_case_extension.cpp
  test_limit_extension.cpp
  test_dataset.cpp
)
target_link_libraries(holdfast_tests PRIVATE Qhull::qhullcpp holdfast::core holdfast::solvers holdfast::check holdfast::harness holdfast::report holdfast::api holdfast_app GTest::gtest_main
                      OpenMeshCore holdfast_warnings)
target_compile_definitions(holdfast_tests PRIVATE
  HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
  HOLDFAST_SHARED_MESHES_DIR="${HOLDFAST_SHARED_MESHES}"
  HOLDFAST_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad-input"
  HOLDFAST_CLI="$<TARGET_FILE:holdfast>")
add_dependencies(holdfast_tests holdfast)
# The same false OpenMesh warning as in src/CMakeLists.txt (this file builds an OpenMesh mesh).
set_source_files_properties(test_model_io.cpp test_pictures.cpp test_pictures_3d.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
gtest_discover_tests(holdfast_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The committed reference objects are exactly what the generator writes.
add_test(NAME datasets.regenerate_identical
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:holdfast-datasets>
                 -DDATASETS=${PROJECT_SOURCE_DIR}/datasets -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_datasets.cmake)

# Another project finds the installed package and links holdfast::core.
# It is built with this build's compiler and flags: a sanitizer build's library needs the
# sanitizer's runtime at link time.
add_test(NAME install.consumer_project
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DDATASETS=${PROJECT_SOURCE_DIR}/datasets
                 -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install.consumer_project PROPERTIES TIMEOUT 600)
# The bad-input cases are read when the tests are listed: editing them rebuilds and relists.
set_source_files_properties(test_bad_input.cpp PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad-input/cases.txt)

# The regression table's fast rows, recomputed (reports/README.md: refreshing it on purpose).
add_test(NAME regression.fast_subset
         COMMAND holdfast sweep --check ${PROJECT_SOURCE_DIR}/reports/regression/reference.csv
                 --root ${PROJECT_SOURCE_DIR} --check-max-seconds 0.5 --jobs 2 --quiet)
set_tests_properties(regression.fast_subset PROPERTIES TIMEOUT 120)

# 1,000 objects laid out as YCB's (every one a folder holding textured.obj) swept in 4 shards
# through GNU parallel, merged and reported: one model per object (skipped without parallel).
add_test(NAME harness.dataset_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dataset/run_dataset_test.sh $<TARGET_FILE:holdfast>
                 ${CMAKE_CURRENT_BINARY_DIR}/dataset-work 1000)
set_tests_properties(harness.dataset_parallel PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# A sweep in 3 shards as a real Slurm job array on a one-node cluster that the script starts and
# stops (as root, with munge). Its own label; skipped (exit 77) where Slurm or munge is missing
# or the cluster does not come up. `ctest -L slurm` runs it alone, `ctest -LE slurm` leaves it out.
add_test(NAME harness.slurm_job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_slurm_test.sh $<TARGET_FILE:holdfast>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm-work)
set_tests_properties(harness.slurm_job_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 450 RUN_SERIAL TRUE)
# src/harness/slurm-sweep.sh (the job array, then the merge and report after it) with a fake sbatch
# (tests/slurm/fake-sbatch) on 24 generated objects: the merged log is a single-process sweep's.
add_test(NAME harness.slurm_array_script
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_array_test.sh $<TARGET_FILE:holdfast>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm-array-work 24)
set_tests_properties(harness.slurm_array_script PROPERTIES TIMEOUT 120)
add_subdirectory(serve)
