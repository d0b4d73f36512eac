#pragma once

// Happens-before edges that ThreadSanitizer cannot see by itself, made
// explicit: a hand-off through a library that Debian does not build with
// TSan (OpenCV's TBB pool, Qt's event queue) releases a sync point on one
// thread and acquires it on the other, exactly where the library orders
// them. In any other build these are empty inline functions.
// (docs/testing.md, "What is suppressed, and why")

#if defined(__SANITIZE_THREAD__)
#define TEXSKETCH_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TEXSKETCH_TSAN 1
#endif
#endif
#ifdef TEXSKETCH_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace ts::detail {

inline void tsanRelease([[maybe_unused]] void *point)
{
#ifdef TEXSKETCH_TSAN
    __tsan_release(point);
#endif
}

inline void tsanAcquire([[maybe_unused]] void *point)
{
#ifdef TEXSKETCH_TSAN
    __tsan_acquire(point);
#endif
}

} // namespace ts::detail
