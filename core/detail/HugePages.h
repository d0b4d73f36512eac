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
// Header-only. Call it from the executable's preinit array
// (TS_PREINIT_START_WITH_HUGE_PAGES below), which runs before the shared
// libraries' initialisers: the first start then costs almost nothing, where
// calling it from main() would pay the libraries' start-up (about 0.3 s
// here) twice.

#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#include <unistd.h>
#define TS_MALLOC_HUGE_PAGES 1 // (a sanitizer's own allocator reads no glibc tunable)
#endif

namespace ts {

/// Starts this program again with the tunables above when the environment
/// `envp` does not choose them. Runs before the C library's own start-up
/// (from the preinit array), so it reads `envp` itself and calls nothing
/// that needs the environment or the heap.
inline void startWithHugePages([[maybe_unused]] char **argv, [[maybe_unused]] char **envp)
{
#ifdef TS_MALLOC_HUGE_PAGES
    static const char ours[] = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=1073741824:glibc.malloc.arena_max=1";
    static const char name[] = "GLIBC_TUNABLES=";
    static char merged[4096];
    static char *env[2048];
    const size_t nameLength = sizeof name - 1;
    const char *previous = nullptr;
    size_t n = 0;
    for (char **e = envp; e && *e; ++e) {
        if (std::strcmp(*e, "TEXSKETCH_HUGEPAGES=0") == 0)
            return;
        if (std::strncmp(*e, name, nameLength) == 0) {
            if (std::strstr(*e, "glibc.malloc."))
                return; // chosen by whoever started us (or by us, before the exec)
            previous = *e + nameLength;
            continue;
        }
        if (n + 2 >= sizeof env / sizeof env[0])
            return;
        env[n++] = *e;
    }
    const size_t previousLength = previous ? std::strlen(previous) : 0;
    if (nameLength + previousLength + 1 + sizeof ours > sizeof merged)
        return;
    char *out = merged;
    std::memcpy(out, name, nameLength);
    out += nameLength;
    if (previousLength > 0) {
        std::memcpy(out, previous, previousLength);
        out += previousLength;
        *out++ = ':';
    }
    std::memcpy(out, ours, sizeof ours); // (with its terminating zero)
    env[n++] = merged;
    env[n] = nullptr;
    ::execve("/proc/self/exe", argv, env);
    // Not possible here: the program goes on as it is.
#endif
}

/// Registers `filter(argc, argv)` -> startWithHugePages(argv, envp) in the
/// executable's preinit array (use once, in the file with main()).
#define TS_PREINIT_START_WITH_HUGE_PAGES(filter)                                                                       \
    namespace {                                                                                                        \
    void tsPreinitHugePages(int argc, char **argv, char **envp)                                                        \
    {                                                                                                                  \
        if (filter(argc, argv))                                                                                        \
            ts::startWithHugePages(argv, envp);                                                                        \
    }                                                                                                                  \
    [[gnu::used, gnu::section(".preinit_array")]] void (*const tsPreinitHugePagesEntry)(int, char **,                  \
                                                                                        char **) = tsPreinitHugePages; \
    }

/// The filter of a program that always wants the settings (the editor, the benchmarks).
inline bool everyStart(int, char **)
{
    return true;
}

/// Whether this process started with malloc set for big arrays (for benchmarks to say).
inline bool startedWithHugePages()
{
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    return tunables && std::strstr(tunables, "glibc.malloc.hugetlb=1") != nullptr;
}

/// One line saying whether the settings are on, for a benchmark's output.
inline void printMallocSettings()
{
    std::printf("malloc for big arrays (huge pages, one heap): %s\n", startedWithHugePages() ? "on" : "off");
}

} // namespace ts
