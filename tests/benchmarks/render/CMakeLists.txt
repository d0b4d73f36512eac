# texsketch_bench_render: run by hand (docs/performance.md), not a CTest test.
#   texsketch_bench_render [megapixels=1] [repeats=15]
# Compares the compositor with cv::remap (INTER_LINEAR) on the same uv map and
# with a memcpy of the output, in one run, with OpenCV's threads and with one.
add_executable(texsketch_bench_render RenderBenchmark.cpp)
target_link_libraries(texsketch_bench_render PRIVATE texsketch_core texsketch_warnings opencv_core opencv_imgproc)
target_include_directories(texsketch_bench_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
