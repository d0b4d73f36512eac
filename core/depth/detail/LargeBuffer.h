#pragma once

// An allocator for the large per-pixel arrays of core/depth and core/uv (their
// scratch arrays, and the link offsets of uv/UvLinks.h). Arrays of 4 MiB or more are 2 MiB aligned and, on
// Linux, marked for transparent huge pages (madvise), so first touching a
// multi-megapixel array costs a few hundred page faults instead of tens of
// thousands; on the shared development VM that was half the depth stage's
// time. Smaller arrays use malloc.
//
// resize() leaves new elements default-initialised (uninitialised for
// arithmetic types): the solvers write every element before reading it, and
// a value-initialising resize would zero, and so first touch, each page once
// more. assign(n, value) still fills.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ts::detail {

template <typename T>
struct LargeBufferAllocator {
    using value_type = T;

    LargeBufferAllocator() = default;
    template <typename U>
    LargeBufferAllocator(const LargeBufferAllocator<U> &) noexcept
    { }

    T *allocate(std::size_t n)
    {
        const std::size_t bytes = n * sizeof(T);
        constexpr std::size_t huge = std::size_t(2) << 20;
        void *p = nullptr;
        if (bytes >= 2 * huge) {
            const std::size_t rounded = (bytes + huge - 1) / huge * huge;
            p = std::aligned_alloc(huge, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
            if (p)
                madvise(p, rounded, MADV_HUGEPAGE);
#endif
        } else {
            p = std::malloc(bytes > 0 ? bytes : 1);
        }
        if (!p)
            throw std::bad_alloc();
        return static_cast<T *>(p);
    }
    void deallocate(T *p, std::size_t) noexcept
    {
        std::free(p);
    }

    /// Default- rather than value-initialisation (see above).
    template <typename U>
    void construct(U *p) noexcept(std::is_nothrow_default_constructible_v<U>)
    {
        ::new (static_cast<void *>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U *p, Args &&...args)
    {
        ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
    }

    template <typename U>
    bool operator==(const LargeBufferAllocator<U> &) const noexcept
    {
        return true;
    }
};

template <typename T>
using LargeVector = std::vector<T, LargeBufferAllocator<T>>;

} // namespace ts::detail
