// libFuzzer target: decoding an image through OpenImageIO with the
// project's limits. Built with clang only: -DTEXSKETCH_BUILD_FUZZERS=ON
// (docs/testing.md). Seeds: corpus/image.
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ts::fuzz::decodeImageBytes({data, size});
    return 0;
}
