#include "cli/Cli.h"

int main(int argc, char *argv[])
{
    return ts::runCli(argc, argv);
}
