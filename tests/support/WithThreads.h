#pragma once

// Runs a computation with OpenCV's thread pool (the engine's parallelFor)
// limited, for the tests that check a result does not depend on the number
// of threads.

#include <opencv2/core/utility.hpp>

namespace ts::test {

/// Runs f with OpenCV's pool limited to `threads` (0: one thread, the
/// caller's), then restores it; returns f's result.
template <class F>
auto withThreads(int threads, F &&f)
{
    const int before = cv::getNumThreads();
    cv::setNumThreads(threads);
    auto result = f();
    cv::setNumThreads(before);
    return result;
}

} // namespace ts::test
