#pragma once

// Transparent huge pages for malloc, asked for when a program starts.
//
// The engine's large arrays (grids, fields, the solver's hierarchy, the
// composite) are written once and read a few times. Where the kernel gives
// transparent huge pages only on request (Debian's default, "madvise"),
// every 4 KiB page of them costs a page fault, about a third of a first
// update's time. glibc's malloc asks for huge pages when its tunable
// glibc.malloc.hugetlb is 1, which it reads only when a process starts, so a
// program that wants them starts itself again once with it set: exec keeps
// the process id, its limits and open files. Nothing happens when the
// tunable is already chosen (by us, or by whoever started us), when
// TEXSKETCH_HUGEPAGES=0, or when exec fails (the program goes on as it is).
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
    if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb"))
        return;
    const std::string previous = tunables ? tunables : "";
    const std::string value = previous.empty() ? "glibc.malloc.hugetlb=1" : previous + ":glibc.malloc.hugetlb=1";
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

/// Whether this process started with malloc's huge pages (for benchmarks to say).
inline bool startedWithHugePages()
{
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    return tunables && std::strstr(tunables, "glibc.malloc.hugetlb=1") != nullptr;
}

} // namespace ts
