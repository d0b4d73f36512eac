// Replays the fuzzers' seed corpus and every input a fuzzer ever crashed on
// (regressions/) through the fuzzers' own entry points, in the normal suite
// and under the sanitizers. Seeds named valid-* must load; seeds named
// broken-* must be refused with a message; a regression file must do either,
// without crashing.
#include "FuzzEntryPoints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const fs::path &dir)
{
    std::vector<fs::path> out;
    if (fs::is_directory(dir))
        for (const auto &e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename().string().front() != '.'
                && e.path().filename() != "README.md")
                out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::uint8_t> bytesOf(const fs::path &p)
{
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

bool startsWith(const std::string &s, const char *prefix)
{
    return s.rfind(prefix, 0) == 0;
}

using Entry = ts::fuzz::Outcome (*)(std::span<const std::uint8_t>);

void checkSeeds(const char *subject, Entry entry, int minValid, int minBroken)
{
    int valid = 0, broken = 0;
    for (const fs::path &p : filesIn(fs::path(TEXSKETCH_FUZZ_DIR) / "corpus" / subject)) {
        const std::string name = p.filename().string();
        const std::vector<std::uint8_t> bytes = bytesOf(p);
        const ts::fuzz::Outcome r = entry(bytes);
        if (startsWith(name, "valid-")) {
            EXPECT_TRUE(r.loaded) << name << ": " << r.error;
            ++valid;
        } else if (startsWith(name, "broken-")) {
            EXPECT_FALSE(r.loaded) << name << " was accepted";
            EXPECT_FALSE(r.error.empty()) << name;
            ++broken;
        } else {
            ADD_FAILURE() << name << ": seed names start with valid- or broken-";
        }
    }
    EXPECT_GE(valid, minValid);
    EXPECT_GE(broken, minBroken);
}

void replayRegressions(const char *subject, Entry entry)
{
    for (const fs::path &p : filesIn(fs::path(TEXSKETCH_FUZZ_DIR) / "regressions" / subject)) {
        SCOPED_TRACE(p.filename().string());
        const ts::fuzz::Outcome r = entry(bytesOf(p));
        EXPECT_TRUE(r.loaded || !r.error.empty());
    }
}

} // namespace

TEST(FuzzReplay, ProjectSeedsLoadOrAreRefusedWithAMessage)
{
    checkSeeds("project", ts::fuzz::loadProjectBytes, 2, 6);
}

TEST(FuzzReplay, ProjectRegressionsNeverCrash)
{
    replayRegressions("project", ts::fuzz::loadProjectBytes);
}

TEST(FuzzReplay, ImageSeedsDecodeOrAreRefusedWithAMessage)
{
    checkSeeds("image", ts::fuzz::decodeImageBytes, 4, 3);
}

TEST(FuzzReplay, ImageRegressionsNeverCrash)
{
    replayRegressions("image", ts::fuzz::decodeImageBytes);
}

TEST(FuzzReplay, TheFormatHintFollowsTheMagicBytes)
{
    auto hint = [](const std::string &s) {
        return ts::fuzz::imageNameHint({reinterpret_cast<const std::uint8_t *>(s.data()), s.size()});
    };
    EXPECT_EQ(hint("\x89PNG\r\n"), "image.png");
    EXPECT_EQ(hint("\xff\xd8\xff"), "image.jpg");
    EXPECT_EQ(hint(std::string("II*\0", 4)), "image.tif");
    EXPECT_EQ(hint("v/1\x01"), "image.exr");
    EXPECT_EQ(hint("xyz"), "image.png");
}
