# texsketch_bench_edges: run by hand (docs/performance.md), not a CTest test.
#   texsketch_bench_edges [megapixels=12] [--step PX]
add_executable(texsketch_bench_edges EdgeBenchmark.cpp)
target_link_libraries(texsketch_bench_edges PRIVATE texsketch_core texsketch_warnings opencv_core opencv_imgproc)
target_include_directories(texsketch_bench_edges SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
