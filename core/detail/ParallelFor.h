#pragma once

// cv::parallel_for_ with its fork and join visible to ThreadSanitizer.
// OpenCV runs the loop on TBB's pool, which Debian does not build with
// ThreadSanitizer, so TSan cannot see that the bands start after the caller
// prepared their inputs and end before parallel_for_ returns; it then reports
// the caller's later use or free of those inputs as races. In a TSan build the
// caller releases a start point that every band acquires, and every band
// releases an end point that the caller acquires after the loop: exactly the
// ordering the pool gives, and no more, so the bands stay unordered against
// each other and TSan still checks them. Elsewhere this is plain
// cv::parallel_for_. (docs/testing.md)

#include <opencv2/core/utility.hpp>

#include "detail/TsanSync.h"

namespace ts::detail {

template <class Body>
void parallelFor(const cv::Range &range, const Body &body)
{
    // A ParallelLoopBody on our stack rather than parallel_for_'s
    // std::function overload, whose wrapper dies inside OpenCV's header code.
    struct Loop final : cv::ParallelLoopBody {
        const Body &body;
        mutable char start = 0, end = 0; // TSan sync points
        explicit Loop(const Body &b)
            : body(b)
        { }
        void operator()(const cv::Range &r) const override
        {
            tsanAcquire(&start);
            body(r);
            tsanRelease(&end);
        }
    } loop(body);
    tsanRelease(&loop.start);
    cv::parallel_for_(range, loop);
    tsanAcquire(&loop.end);
}

} // namespace ts::detail
