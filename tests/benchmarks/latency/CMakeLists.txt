# Edit-to-pixels latency through the real document commands and worker.
add_executable(texsketch_bench_latency LatencyBenchmark.cpp)
target_link_libraries(texsketch_bench_latency PRIVATE texsketch_document texsketch_warnings)
