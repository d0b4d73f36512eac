# The editor's interactive loop through the real pipeline: a texture drag.
add_executable(texsketch_bench_pipeline PipelineBenchmark.cpp)
target_link_libraries(texsketch_bench_pipeline PRIVATE texsketch_core texsketch_warnings)
