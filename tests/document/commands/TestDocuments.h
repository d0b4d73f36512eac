#pragma once

// Small documents built in memory for the document-layer tests.

#include "Document.h"

#include <memory>

namespace ts::test {

/// A W x H RGB image, encoded as PNG, with a gradient so it is not uniform.
EncodedImage makeImage(int width, int height);
/// A region with a square silhouette from (x, y) of side s.
Region squareRegion(const std::string &id, double x, double y, double s);
/// A document around a 64 x 48 image with regions "a" and "b".
std::unique_ptr<Document> makeDocument();

} // namespace ts::test
