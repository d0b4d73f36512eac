// AtomicFile: a failed write, a full disk included, keeps the old file and
// leaves nothing behind; a good one replaces the file whole.

#include "image/AtomicFile.h"
#include "image/ImageIO.h"

#include "support/FileSizeLimit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>

using namespace ts;
using ts::test::FileSizeLimit;
namespace fs = std::filesystem;

namespace {

struct AtomicFileTest : ::testing::Test {
    fs::path dir;
    void SetUp() override
    {
        dir = fs::path(::testing::TempDir())
            / ("atomic-" + std::to_string(::getpid()) + "-"
               + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string file(const char *name) const { return (dir / name).string(); }
    std::vector<std::string> entries() const
    {
        std::vector<std::string> out;
        for (const auto &e : fs::directory_iterator(dir))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string contents(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::string &path, const std::string &bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

ImageBuffer noise(int w, int h)
{
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    std::uint32_t seed = 7;
    for (int y = 0; y < h; ++y)
        for (int i = 0; i < w * 3; ++i) {
            seed = seed * 1103515245u + 12345u;
            img.line(y)[i] = static_cast<std::uint8_t>(seed >> 24);
        }
    return img;
}

TEST_F(AtomicFileTest, ReplacesTheFileWholeAndKeepsItsPermissions)
{
    const std::string target = file("a.bin");
    put(target, "old");
    ::chmod(target.c_str(), 0640);
    const std::string data(100000, 'n');
    EXPECT_TRUE(writeFileAtomically(target, {reinterpret_cast<const std::uint8_t *>(data.data()), data.size()}));
    EXPECT_EQ(contents(target), data);
    struct stat st { };
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(entries(), std::vector<std::string>{"a.bin"});

    // A new file gets rw-r--r--; a symbolic link is written through.
    const std::string fresh = file("b.bin");
    EXPECT_TRUE(writeFileAtomically(fresh, {reinterpret_cast<const std::uint8_t *>(data.data()), 10}));
    ASSERT_EQ(::stat(fresh.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0644u);
    fs::create_symlink("b.bin", dir / "link.bin");
    EXPECT_TRUE(writeFileAtomically(file("link.bin"), {reinterpret_cast<const std::uint8_t *>(data.data()), 5}));
    EXPECT_TRUE(fs::is_symlink(dir / "link.bin"));
    EXPECT_EQ(contents(fresh), data.substr(0, 5));
}

TEST_F(AtomicFileTest, AFullDiskKeepsTheOldFileAndSaysWhy)
{
    const std::string target = file("a.bin");
    put(target, "the old content");
    const std::string data(64 * 1024, 'n');
    std::string error;
    {
        FileSizeLimit limit(16 * 1024);
        error =
            writeFileAtomically(target, {reinterpret_cast<const std::uint8_t *>(data.data()), data.size()}).message();
    }
    EXPECT_EQ(error, "cannot write the file: File too large");
    EXPECT_EQ(contents(target), "the old content");
    EXPECT_EQ(entries(), std::vector<std::string>{"a.bin"});
}

TEST_F(AtomicFileTest, AFolderThatIsNotThereOrAFolderAsTargetFail)
{
    EXPECT_EQ(writeFileAtomically(file("no/such/a.bin"), {}).message(),
              "cannot create the file: No such file or directory");
    fs::create_directory(dir / "sub");
    EXPECT_EQ(writeFileAtomically(file("sub"), {}).message(), "cannot create the file: Is a directory");
    EXPECT_EQ(entries(), std::vector<std::string>{"sub"});
}

TEST_F(AtomicFileTest, AbandonedOrFailedWritesLeaveNothing)
{
    const std::string target = file("a.bin");
    put(target, "old");
    {
        AtomicFile f(target);
        ASSERT_TRUE(f.open());
        EXPECT_TRUE(f.write("new", 3));
        EXPECT_EQ(entries().size(), 2u); // the temporary, hidden
        EXPECT_EQ(fs::path(f.temporaryPath()).filename().string().rfind(".a.bin-", 0), 0u);
    } // not committed
    EXPECT_EQ(contents(target), "old");
    EXPECT_EQ(entries(), std::vector<std::string>{"a.bin"});
}

// The regression of the PNG and JPEG writers: OpenImageIO's own file output
// lost the error of a full disk and left a truncated file with "success".
TEST_F(AtomicFileTest, ImageWritersReportAFullDiskForEveryFormat)
{
    const ImageBuffer img = noise(200, 150); // 90 000 bytes of noise: no format packs it in 8 KiB
    for (const char *name : {"out.png", "out.jpg", "out.tif", "out.exr"}) {
        SCOPED_TRACE(name);
        const std::string target = file(name);
        put(target, "the old image");
        std::string error;
        {
            FileSizeLimit limit(8 * 1024);
            error = writeImageFile(target, img).message();
        }
        EXPECT_NE(error.find("File too large"), std::string::npos) << error;
        EXPECT_EQ(contents(target), "the old image");
        EXPECT_EQ(entries(), std::vector<std::string>{name});
        fs::remove(target);
        // Without the limit the same write works and reads back.
        const Expected<void> written = writeImageFile(target, img);
        EXPECT_TRUE(written) << written.message();
        const Expected<ImageBuffer> back = readImageFile(target);
        ASSERT_TRUE(back) << back.message();
        EXPECT_EQ(back->width(), 200);
        fs::remove(target);
    }
}

} // namespace
