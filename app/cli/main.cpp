#include "cli/Cli.h"

#include "detail/HugePages.h"

#include <cstring>

int main(int argc, char *argv[])
{
    // The commands that compute regions start with huge pages for malloc
    // (detail/HugePages.h); the others start as they are.
    const char *command = argc >= 2 ? argv[1] : "";
    for (const char *heavy : {"render", "info", "export-layers", "export-maps"})
        if (std::strcmp(command, heavy) == 0)
            ts::startWithHugePages(argv);
    return ts::runCli(argc, argv);
}
