# texsketch_bench_normals: run by hand (docs/performance.md), not a CTest test.
add_executable(texsketch_bench_normals NormalSolverBenchmark.cpp)
target_link_libraries(texsketch_bench_normals PRIVATE texsketch_core texsketch_warnings)
