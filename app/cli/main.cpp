#include "cli/Cli.h"

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace {

/// The engine's large arrays are filled once and read a few times: on this
/// kernel's default ("madvise") every 4 KiB page of them costs a fault, a
/// third of a batch render's CPU time. glibc's malloc asks for transparent
/// huge pages when its tunable glibc.malloc.hugetlb is 1, which it reads
/// only when a process starts: so the command line starts itself again once
/// with it set (the same process: exec keeps its id, limits and files).
/// Only the commands that compute regions; TEXSKETCH_CLI_HUGEPAGES=0 keeps
/// the default.
void startWithHugePages(int argc, char *argv[])
{
#if defined(__linux__) && defined(__GLIBC__)
    if (argc < 2)
        return;
    const std::string command = argv[1];
    if (command != "render" && command != "info" && command != "export-layers" && command != "export-maps")
        return;
    if (const char *off = std::getenv("TEXSKETCH_CLI_HUGEPAGES"); off && std::strcmp(off, "0") == 0)
        return;
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb"))
        return; // already chosen (by us, or by whoever started us)
    std::string value = "glibc.malloc.hugetlb=1";
    if (tunables && *tunables)
        value = std::string(tunables) + ":" + value;
    if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
        return;
    ::execv("/proc/self/exe", argv);
    // Not possible here: go on as we are, without the setting in our children.
    if (tunables)
        ::setenv("GLIBC_TUNABLES", tunables, 1);
    else
        ::unsetenv("GLIBC_TUNABLES");
#else
    (void)argc;
    (void)argv;
#endif
}

} // namespace

int main(int argc, char *argv[])
{
    startWithHugePages(argc, argv);
    return ts::runCli(argc, argv);
}
