#include "cli/Cli.h"

#include "detail/HugePages.h"

#include <cstring>

namespace {

/// The commands that compute regions start with malloc set for big arrays
/// (detail/HugePages.h); the others start as they are.
bool computesRegions(int argc, char **argv)
{
    if (argc < 2)
        return false;
    for (const char *heavy : {"render", "info", "export-layers", "export-maps"})
        if (std::strcmp(argv[1], heavy) == 0)
            return true;
    return false;
}

} // namespace

TS_PREINIT_START_WITH_HUGE_PAGES(computesRegions)

int main(int argc, char *argv[])
{
    return ts::runCli(argc, argv);
}
