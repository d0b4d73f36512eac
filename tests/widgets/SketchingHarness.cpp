// The harness's helpers that need more than Qt (SketchingHarness.h).

#include "SketchingHarness.h"

#include <OpenImageIO/imageio.h>

namespace ts::test {

Subimages readSubimages(const QString &path)
{
    Subimages out;
    auto in = OIIO::ImageInput::open(path.toStdString());
    if (!in) {
        out.error = OIIO::geterror();
        return out;
    }
    out.first = QSize(in->spec().width, in->spec().height);
    out.count = 0;
    while (in->seek_subimage(out.count, 0))
        ++out.count;
    in->close();
    return out;
}

} // namespace ts::test
