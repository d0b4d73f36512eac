// libFuzzer target: the .tsk project loader (ZIP container, project.json and
// every image in it). Built with clang only: -DTEXSKETCH_BUILD_FUZZERS=ON
// (docs/testing.md). Seeds: corpus/project.
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ts::fuzz::loadProjectBytes({data, size});
    return 0;
}
