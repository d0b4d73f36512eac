#pragma once

// Row bands for the per-pixel loops of core/depth and core/uv, on both cores
// (detail/ParallelFor.h). The split into bands depends only on the
// grid's height, not on the thread count, so a loop that sums per band and
// then adds the bands in order gives the same result however many threads
// run it. Small grids run in the calling thread.

#include "detail/ParallelFor.h"

#include <algorithm>

namespace ts::detail {

struct RowBands {
    int rows = 0, count = 1;
    static constexpr int maxCount = 64;
    explicit RowBands(int height, int minRows = 32)
        : rows(height)
        , count(std::clamp(height / std::max(1, minRows), 1, maxCount))
    { }
    int begin(int b) const { return static_cast<int>(static_cast<long long>(rows) * b / count); }
    int end(int b) const { return static_cast<int>(static_cast<long long>(rows) * (b + 1) / count); }
};

/// Work (pixels) below which a loop is not worth a fork.
constexpr long long parallelMinWork = 65536;

/// body(j0, j1, band) for every band of `bands`.
template <class Body>
void forRowBands(const RowBands &bands, long long work, const Body &body)
{
    if (bands.count == 1 || work < parallelMinWork) {
        for (int b = 0; b < bands.count; ++b)
            body(bands.begin(b), bands.end(b), b);
        return;
    }
    parallelFor(cv::Range(0, bands.count), [&](const cv::Range &r) {
        for (int b = r.start; b < r.end; ++b)
            body(bands.begin(b), bands.end(b), b);
    });
}

/// body(j0, j1) over rows [0, height) in bands.
template <class Body>
void parallelRows(int height, long long work, const Body &body)
{
    forRowBands(RowBands(height), work, [&](int j0, int j1, int) { body(j0, j1); });
}

} // namespace ts::detail
