// Expected<T>: a value or an Error (failed, with a message, or cancelled),
// for values that copy, values that only move, and no value at all.

#include "model/Expected.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

using namespace ts;

namespace {

Expected<int> half(int n)
{
    if (n % 2 != 0)
        return Error::failed("\"" + std::to_string(n) + "\" is odd");
    return n / 2;
}

Expected<int> quarter(int n)
{
    Expected<int> h = half(n);
    if (!h)
        return h.error(); // passed up unchanged
    return half(*h);
}

} // namespace

TEST(Expected, holdsAValue)
{
    const Expected<int> r = half(8);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(static_cast<bool>(r));
    EXPECT_FALSE(r.cancelled());
    EXPECT_EQ(r.value(), 4);
    EXPECT_EQ(*r, 4);
    EXPECT_EQ(r.message(), "");
    EXPECT_THROW((void)r.error(), std::bad_variant_access);

    Expected<std::string> s(std::string("abc"));
    EXPECT_EQ(s->size(), 3u);
    s->append("d");
    EXPECT_EQ(*s, "abcd");
}

TEST(Expected, holdsAnErrorWithItsMessage)
{
    const Expected<int> r = half(7);
    ASSERT_FALSE(r.ok());
    EXPECT_FALSE(static_cast<bool>(r));
    EXPECT_FALSE(r.cancelled());
    EXPECT_EQ(r.error().kind, Error::Kind::Failed);
    EXPECT_FALSE(r.error().isCancelled());
    EXPECT_EQ(r.error().message, "\"7\" is odd");
    EXPECT_EQ(r.message(), "\"7\" is odd");
    EXPECT_THROW((void)r.value(), std::bad_variant_access);
}

TEST(Expected, passesAnErrorUpUnchanged)
{
    EXPECT_EQ(*quarter(12), 3);
    EXPECT_EQ(quarter(6).message(), "\"3\" is odd");
    EXPECT_EQ(quarter(5).message(), "\"5\" is odd");
}

TEST(Expected, keepsUtf8Messages)
{
    const Expected<int> r = Error::failed("\xE2\x80\x9C"
                                          "caf\xC3\xA9.png\xE2\x80\x9D: no such file");
    EXPECT_EQ(r.message(),
              "\xE2\x80\x9C"
              "caf\xC3\xA9.png\xE2\x80\x9D: no such file");
}

TEST(Expected, holdsAMoveOnlyValue)
{
    Expected<std::unique_ptr<std::vector<int>>> r = std::make_unique<std::vector<int>>(3, 7);
    ASSERT_TRUE(r);
    EXPECT_EQ((*r)->size(), 3u);
    const int *data = (*r)->data();

    // Moved out, not copied: the same buffer.
    std::unique_ptr<std::vector<int>> taken = std::move(r).value();
    ASSERT_TRUE(taken);
    EXPECT_EQ(taken->data(), data);

    Expected<std::unique_ptr<std::vector<int>>> again = std::make_unique<std::vector<int>>(2, 1);
    std::unique_ptr<std::vector<int>> viaStar = *std::move(again);
    EXPECT_EQ(viaStar->size(), 2u);

    Expected<std::unique_ptr<int>> bad = Error::failed("no");
    EXPECT_FALSE(bad);
    EXPECT_EQ(bad.message(), "no");

    // The Expected itself moves.
    Expected<std::unique_ptr<int>> moved = std::make_unique<int>(5);
    Expected<std::unique_ptr<int>> target = std::move(moved);
    ASSERT_TRUE(target);
    EXPECT_EQ(**target, 5);
}

TEST(Expected, voidIsSuccessOrAnError)
{
    const Expected<void> ok;
    EXPECT_TRUE(ok.ok());
    EXPECT_TRUE(static_cast<bool>(ok));
    EXPECT_FALSE(ok.cancelled());
    EXPECT_EQ(ok.message(), "");

    const Expected<void> failed = Error::failed("\"out.png\": No space left on device");
    EXPECT_FALSE(failed.ok());
    EXPECT_FALSE(static_cast<bool>(failed));
    EXPECT_FALSE(failed.cancelled());
    EXPECT_EQ(failed.error().kind, Error::Kind::Failed);
    EXPECT_EQ(failed.message(), "\"out.png\": No space left on device");

    auto save = [](bool full) -> Expected<void> {
        if (full)
            return Error::failed("full");
        return {};
    };
    EXPECT_TRUE(save(false));
    EXPECT_EQ(save(true).message(), "full");
}

TEST(Expected, cancelledIsNotSuccessAndHasNoMessage)
{
    const Error c = Error::cancelled();
    EXPECT_TRUE(c.isCancelled());
    EXPECT_EQ(c.kind, Error::Kind::Cancelled);
    EXPECT_EQ(c.message, "");

    const Expected<void> v = Error::cancelled();
    EXPECT_FALSE(v.ok());
    EXPECT_FALSE(static_cast<bool>(v));
    EXPECT_TRUE(v.cancelled());
    EXPECT_EQ(v.message(), "");

    const Expected<int> i = Error::cancelled();
    EXPECT_FALSE(i.ok());
    EXPECT_TRUE(i.cancelled());
    EXPECT_TRUE(i.error().isCancelled());
    EXPECT_EQ(i.message(), "");

    EXPECT_FALSE(Error::failed("x").isCancelled());
}
