# texsketch_bench_uv: run by hand (docs/performance.md), not a CTest test.
#   texsketch_bench_uv [megapixels=2] [--quality] [--ldlt]
add_executable(texsketch_bench_uv UvBenchmark.cpp)
target_link_libraries(texsketch_bench_uv PRIVATE texsketch_core texsketch_warnings Eigen3::Eigen)
