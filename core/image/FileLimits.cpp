#include "image/FileLimits.h"

namespace ts {
namespace {

/// 100000000 as "100 000 000": the limits are read by people.
std::string grouped(std::int64_t n)
{
    std::string digits = std::to_string(n);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0)
            out += ' ';
        out += digits[i];
    }
    return out;
}

} // namespace

std::string imageSizeError(std::int64_t width, std::int64_t height, const FileLimits &limits)
{
    if (width <= 0 || height <= 0)
        return "the image has no pixels";
    const std::string size = "the image is " + std::to_string(width) + " x " + std::to_string(height) + " pixels";
    if (width > limits.maxImageSide || height > limits.maxImageSide)
        return size + ", larger than the limit of " + std::to_string(limits.maxImageSide) + " pixels a side";
    if (width * height > limits.maxImagePixels)
        return size + " (" + grouped(width * height) + " in all), more than the limit of "
            + grouped(limits.maxImagePixels) + " pixels";
    return {};
}

} // namespace ts
