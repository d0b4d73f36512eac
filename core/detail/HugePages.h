#pragma once

// malloc set for the engine's big arrays, when a program starts.
//
// The engine's large arrays (grids, fields, the solver's hierarchy, depth,
// texture coordinates, the composite) are written once and read a few
// times, and a first update makes and frees hundreds of MiB of them. With
// glibc's defaults each such array is a fresh mmap: where the kernel gives
// transparent huge pages only on request (Debian's default, "madvise")
// every 4 KiB page of it costs a fault and a zeroing, and even with huge
// pages the kernel zeroes every new one (about a third of a 2 MP first
// update). Three of glibc's tunables change that:
//   glibc.malloc.hugetlb=1          huge pages for what malloc maps (madvise)
//   glibc.malloc.mmap_threshold=1G  big arrays from the heap, so that what one
//                                   stage frees the next reuses, unzeroed
//   glibc.malloc.arena_max=1        one heap for every thread, so that the
//                                   editor's worker thread reuses it too
// (measured in docs/performance.md). The cost: freed memory inside the heap
// stays with the process for the next array instead of going back to the
// system; the peak is the same. glibc reads its tunables only when a process
// starts, so a program that wants them starts itself again once with them
// set: exec keeps the process id, its limits and open files. Nothing happens
// when GLIBC_TUNABLES already sets any of glibc.malloc's (whoever started us
// chose), when TEXSKETCH_HUGEPAGES=0, in sanitizer builds (their allocators
// read no glibc tunable), or when exec fails (the program goes on as it is).
// Header-only; call it first thing in main().

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#include <unistd.h>
#define TS_MALLOC_HUGE_PAGES 1 // (a sanitizer's own allocator reads no glibc tunable)
#endif

namespace ts {

inline void startWithHugePages([[maybe_unused]] char *argv[])
{
#ifdef TS_MALLOC_HUGE_PAGES
    if (const char *off = std::getenv("TEXSKETCH_HUGEPAGES"); off && std::strcmp(off, "0") == 0)
        return;
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc."))
        return;
    const std::string ours = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=1073741824:glibc.malloc.arena_max=1";
    const std::string previous = tunables ? tunables : "";
    const std::string value = previous.empty() ? ours : previous + ":" + ours;
    if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
        return;
    ::execv("/proc/self/exe", argv);
    // Not possible here: go on as we are, and leave our children as they were.
    if (tunables)
        ::setenv("GLIBC_TUNABLES", previous.c_str(), 1);
    else
        ::unsetenv("GLIBC_TUNABLES");
#endif
}

/// Whether this process started with malloc set for big arrays (for benchmarks to say).
inline bool startedWithHugePages()
{
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    return tunables && std::strstr(tunables, "glibc.malloc.hugetlb=1") != nullptr;
}

} // namespace ts
