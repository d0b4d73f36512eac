#pragma once

// texsketch-cli, as shared/spec/tsk-v1.md describes it. Exit status 0 on
// success; 1 when an input is bad or an output cannot be written, with one
// line on stderr that begins "error:"; 2 on a usage error. A failed command
// leaves no partial output file and never changes its input.

#include <QStringList>

namespace ts {

enum CliExit {
    CliOk = 0,
    CliBadInput = 1,
    CliUsage = 2
};

int runCli(int argc, char *argv[]);
/// The same, on already split arguments (without the program name).
int runCli(const QStringList &arguments);

} // namespace ts
