# Micro-benchmarks of the kernel and the solvers (Google Benchmark):
#   ./bench/holdfast_bench --benchmark_filter=Quality
add_executable(holdfast_bench bench_kernel.cpp)
target_link_libraries(holdfast_bench PRIVATE holdfast::core holdfast::solvers benchmark::benchmark_main
                      holdfast_warnings)
target_compile_definitions(holdfast_bench PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")

# Agreement of the LP check with the kernel over random sets (README, "LP check"):
#   ./bench/holdfast_check_accuracy [SETS_PER_MODEL [SEED]]
add_executable(holdfast_check_accuracy check_accuracy.cpp)
target_link_libraries(holdfast_check_accuracy PRIVATE holdfast::check holdfast::core fmt::fmt holdfast_warnings)
target_compile_definitions(holdfast_check_accuracy PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
