#pragma once

// A file-size limit for the current process (RLIMIT_FSIZE), for tests of
// writers on a "full disk": while it lives, writes past `bytes` fail with
// EFBIG ("File too large"), as a full disk's fail with ENOSPC. SIGXFSZ is
// ignored, else the kernel would end the test.

#include <gtest/gtest.h>

#include <csignal>

#include <sys/resource.h>

namespace ts::test {

struct FileSizeLimit {
    rlimit saved{};
    void (*savedHandler)(int) = nullptr;
    explicit FileSizeLimit(rlim_t bytes)
    {
        savedHandler = std::signal(SIGXFSZ, SIG_IGN);
        ::getrlimit(RLIMIT_FSIZE, &saved);
        rlimit rl = saved;
        rl.rlim_cur = bytes;
        EXPECT_EQ(::setrlimit(RLIMIT_FSIZE, &rl), 0);
    }
    ~FileSizeLimit()
    {
        ::setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, savedHandler);
    }
    FileSizeLimit(const FileSizeLimit &) = delete;
    FileSizeLimit &operator=(const FileSizeLimit &) = delete;
};

} // namespace ts::test
