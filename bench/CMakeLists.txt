# Micro-benchmarks of the kernel and the solvers (Google Benchmark):
#   ./bench/holdfast_bench --benchmark_filter=Quality
add_executable(holdfast_bench bench_kernel.cpp)
target_link_libraries(holdfast_bench PRIVATE holdfast::core holdfast::solvers benchmark::benchmark_main
                      holdfast_warnings)
target_compile_definitions(holdfast_bench PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")

# The goals of the annealing solver, measured (see the file's header and README.md):
#   ./bench/holdfast_anneal_goals small --seeds 3
add_executable(holdfast_anneal_goals anneal_goals.cpp)
target_link_libraries(holdfast_anneal_goals PRIVATE holdfast::core holdfast::solvers holdfast_warnings)
target_compile_definitions(holdfast_anneal_goals PRIVATE HOLDFAST_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
