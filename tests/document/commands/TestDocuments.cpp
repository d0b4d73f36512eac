#include "TestDocuments.h"

#include "image/ImageIO.h"

namespace ts::test {

EncodedImage makeImage(int width, int height)
{
    ImageBuffer img(width, height, 3, PixelType::UInt8);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t *p = img.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(x * 255 / std::max(1, width - 1));
            p[1] = static_cast<std::uint8_t>(y * 255 / std::max(1, height - 1));
            p[2] = 128;
        }
    auto bytes = std::make_shared<std::vector<std::uint8_t>>();
    *bytes = encodeImage(img, "image.png").value();
    EncodedImage e;
    e.bytes = bytes;
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    return e;
}

Region squareRegion(const std::string &id, double x, double y, double s)
{
    Region r;
    r.id = id;
    r.name = id;
    r.silhouette = {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}};
    return r;
}

std::unique_ptr<Document> makeDocument()
{
    ProjectFile file;
    file.project.image = "image.png";
    file.images["image.png"] = makeImage(64, 48);
    file.project.regions.push_back(squareRegion("a", 4, 4, 20));
    file.project.regions.push_back(squareRegion("b", 30, 10, 16));
    return Document::fromProjectFile(std::move(file));
}

} // namespace ts::test
