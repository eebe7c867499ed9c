# Google Benchmark programs, each measuring against a baseline in the same run:
#   build/bench/holdfast_bench --benchmark_filter=Q1_FastAgainstHull     the kernel
#   build/bench/holdfast_bench_solvers --benchmark_filter=Swap           whole searches
#   build/bench/holdfast_bench_scale --benchmark_filter=FarthestPoint   the rocker arm, refined
add_executable(holdfast_bench bench_kernel.cpp)
add_executable(holdfast_bench_solvers bench_solvers.cpp)
add_executable(holdfast_bench_scale bench_scale.cpp)
foreach(target holdfast_bench holdfast_bench_solvers holdfast_bench_scale)
  target_link_libraries(${target} PRIVATE holdfast::core holdfast::solvers benchmark::benchmark_main holdfast_warnings)
  target_compile_definitions(${target} PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
endforeach()
# The scan the farthest-point tree replaced is the tests' reference (tests/reference_farthest_point.h).
target_include_directories(holdfast_bench_scale PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(holdfast_bench_scale PRIVATE HOLDFAST_SHARED_MESHES_DIR="${HOLDFAST_SHARED_MESHES}")

# Agreement of the LP check with the kernel over random sets (README, "LP check"):
#   ./bench/holdfast_check_accuracy [SETS_PER_MODEL [SEED]]
add_executable(holdfast_check_accuracy check_accuracy.cpp)
target_link_libraries(holdfast_check_accuracy PRIVATE holdfast::check holdfast::core fmt::fmt holdfast_warnings)
target_compile_definitions(holdfast_check_accuracy PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")

# The goals of the annealing solver (README, "Anneal"):
#   build/bench/holdfast_anneal_goals small|reference [--seeds N] [--jobs N]
add_executable(holdfast_anneal_goals anneal_goals.cpp)
target_link_libraries(holdfast_anneal_goals PRIVATE holdfast::core holdfast::solvers holdfast_warnings)
target_compile_definitions(holdfast_anneal_goals PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
