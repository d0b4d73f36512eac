#pragma once

// Drives the editor window as a user does: tool actions, mouse drags on the
// canvas (at the view points of image points) and on the shape palettes,
// textures dropped from the Textures panel, values typed into fields; and
// reads back what the pipeline made of it (normals, depth) and what an
// export wrote.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "geometry/RegionGrid.h"
#include "palette/PalettePanel.h"
#include "palette/ShapePalettes.h"
#include "panels/RegionsPanel.h"
#include "support/FreshSettings.h"
#include "textures/TexturePanel.h"
#include "tools/TextureTool.h"
#include "tools/ToolEnvironment.h"
#include "worker/DocumentPipeline.h"
#include "worker/ExportJob.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QImage>
#include <QMimeData>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace ts::test {

struct Normal {
    double x = 0, y = 0, z = 0;
};

/// The unit normal of the convex palette at (u, v) (u right, v up): the
/// outside of a hemisphere seen from the front.
inline Normal convexNormal(double u, double v)
{
    return {u, v, std::sqrt(std::max(0.0, 1.0 - u * u - v * v))};
}

/// How many subimages (layers, pages) an OpenImageIO reader finds in a file,
/// and the size of the first; -1 when it cannot open the file.
struct Subimages {
    int count = -1;
    QSize first;
    std::string error;
};
Subimages readSubimages(const QString &path);

struct Sketching : ::testing::Test {
    FreshSettings settings; // before the window
    QTemporaryDir dir;
    MainWindow window;
    QStringList errors;

    Sketching()
    {
        window.setErrorSink([this](const QString &m) { errors << m; });
        window.setSavePrompt([](const QString &) {
            return 0x00800000; /* QMessageBox::Discard */
        });
        window.resize(1400, 900);
        window.show();
        (void)QTest::qWaitForWindowExposed(&window);
        // Lines land exactly where they are drawn: the magnetic tests turn
        // magnetism on (setMagnetic) and wait for the photo's edges.
        setMagnetic(false);
    }

    void setMagnetic(bool on)
    {
        QAction *a = window.findChild<QAction *>(QStringLiteral("magneticOutlines"));
        ASSERT_NE(a, nullptr);
        a->setChecked(on);
    }
    /// Waits until the photo's edges are ready for the magnetic tools.
    bool waitForEdges()
    {
        return QTest::qWaitFor([this] { return env()->edges() != nullptr; }, 20000);
    }

    /// A generated photo: a lit ball on a gradient.
    QString makePhoto(int w = 200, int h = 150)
    {
        QImage img(w, h, QImage::Format_RGB32);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double dx = x - 100, dy = y - 75;
                const int shade = dx * dx + dy * dy < 1600 ? 200 - int(std::hypot(dx + 15, dy + 15) * 2) : 60 + y / 3;
                img.setPixel(x, y, qRgb(std::clamp(shade, 0, 255), std::clamp(shade - 20, 0, 255), 90));
            }
        const QString path = dir.filePath(QStringLiteral("photo.png"));
        img.save(path);
        return path;
    }

    CanvasView *canvas() const { return window.canvas(); }
    Document *doc() const { return window.document(); }
    ToolEnvironment *env() const { return window.findChild<ToolEnvironment *>(); }
    ShapePalettes *palettes() const { return window.findChild<ShapePalettes *>(); }
    QUndoStack *stack() const { return doc()->undoStack(); }
    const Project &project() const { return doc()->project(); }

    void useTool(const QString &id)
    {
        QAction *a = window.findChild<QAction *>(QStringLiteral("tool_") + id);
        ASSERT_NE(a, nullptr) << id.toStdString();
        a->trigger();
    }

    QPoint view(QPointF image) const { return canvas()->mapFromScene(image); }

    /// Waits until the pipeline has solved every edit so far.
    void idle() { ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000)); }
    /// The picture on the canvas: the photo with the textured regions.
    QImage shown() const { return canvas()->shownImage().convertToFormat(QImage::Format_ARGB32); }
    TextureTool *textureTool() const { return qobject_cast<TextureTool *>(canvas()->tool()); }

    /// The solved normal of a region at the image pixel under point p.
    Normal normalAt(const QString &regionId, QPointF p) const
    {
        const RegionResult *r = window.pipeline()->result(regionId);
        if (!r || !r->normals)
            return {};
        const NormalField &f = *r->normals;
        const int i = int(std::floor(p.x())) - f.x0, j = int(std::floor(p.y())) - f.y0;
        if (i < 0 || j < 0 || i >= f.width || j >= f.height)
            return {};
        const float *n = f.at(i, j);
        return {n[0], n[1], n[2]};
    }
    /// The depth of a region at the image pixel under point p.
    double depthAt(const QString &regionId, QPointF p) const
    {
        const DepthMap &d = *window.pipeline()->result(regionId)->depth;
        return d.at(int(std::floor(p.x())) - d.x0, int(std::floor(p.y())) - d.y0);
    }

    /// Drops a texture thumbnail (as dragged from the Textures panel) at image point p.
    bool dropTexture(const QString &textureId, QPointF p)
    {
        const QPoint at = view(p);
        QMimeData data;
        data.setData(QString::fromLatin1(TexturePanel::kMimeType), textureId.toUtf8());
        QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas()->viewport(), &enter);
        QDropEvent drop(QPointF(at), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas()->viewport(), &drop);
        return drop.isAccepted();
    }

    /// Types a value into a spin box as a user does: select all, type, Enter.
    static void typeInto(QAbstractSpinBox *box, const QString &text)
    {
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Return);
    }
    /// The gap field of a split of the current region, as the Parts panel
    /// shows it now (the panel rebuilds its rows, and replaced fields are
    /// deleted later).
    QDoubleSpinBox *gapBox(int split = 0) const
    {
        QTreeWidget *parts = window.regionsPanel()->parts();
        for (QTreeWidgetItemIterator it(parts); *it; ++it)
            if (auto *box = qobject_cast<QDoubleSpinBox *>(parts->itemWidget(*it, 1));
                box && box->objectName() == QStringLiteral("splitGap%1").arg(split))
                return box;
        return nullptr;
    }

    /// Exports layers (the extension picks the format) through the window's
    /// export path, as the Export dialog does.
    bool exportLayered(const QString &path)
    {
        ExportRequest request;
        request.kind = ExportRequest::Kind::Layered;
        request.path = path;
        return window.runExportWithProgress(request);
    }

    /// A drag on the canvas through image points.
    void dragCanvas(const std::vector<QPointF> &points, Qt::KeyboardModifiers mods = {})
    {
        QWidget *vp = canvas()->viewport();
        QTest::mousePress(vp, Qt::LeftButton, mods, view(points.front()));
        for (size_t k = 1; k < points.size(); ++k)
            QTest::mouseMove(vp, view(points[k]));
        QTest::mouseRelease(vp, Qt::LeftButton, mods, view(points.back()));
    }
    void clickCanvas(QPointF p, Qt::KeyboardModifiers mods = {})
    {
        QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, mods, view(p));
    }
    /// Like dragCanvas, with the modifiers held on every move too.
    void dragCanvasWith(const std::vector<QPointF> &points, Qt::KeyboardModifiers mods)
    {
        QWidget *vp = canvas()->viewport();
        QTest::mousePress(vp, Qt::LeftButton, mods, view(points.front()));
        for (size_t k = 1; k < points.size(); ++k) {
            QMouseEvent move(QEvent::MouseMove, view(points[k]), vp->mapToGlobal(view(points[k])), Qt::NoButton,
                             Qt::LeftButton, mods);
            QApplication::sendEvent(vp, &move);
        }
        QTest::mouseRelease(vp, Qt::LeftButton, mods, view(points.back()));
    }
    /// A drag on the canvas along an arc about `c` from angle a0 to a1 (degrees, counter-clockwise).
    void dragArc(QPointF c, double radius, double a0, double a1, Qt::KeyboardModifiers mods = {})
    {
        std::vector<QPointF> pts;
        for (int k = 0; k <= 12; ++k) {
            const double a = (a0 + (a1 - a0) * k / 12.0) * M_PI / 180.0;
            pts.push_back(c + radius * QPointF(std::cos(a), -std::sin(a)));
        }
        dragCanvasWith(pts, mods);
    }

    /// Pixels that differ between two images inside a region's mask.
    int differingInRegion(const QString &regionId, const QImage &a, const QImage &b) const
    {
        const auto g = env()->grid(regionId);
        int n = 0;
        for (int j = 0; j < g->height; ++j)
            for (int i = 0; i < g->width; ++i)
                if (g->isInside(i, j) && a.pixel(g->x0 + i, g->y0 + j) != b.pixel(g->x0 + i, g->y0 + j))
                    ++n;
        return n;
    }
    /// Pixels of `shownImage` that differ from the photo away from a region
    /// (3 px margin around its box).
    int differingOutsideRegion(const QString &regionId, const QImage &shownImage) const
    {
        const QImage photo = doc()->baseQImage().convertToFormat(QImage::Format_ARGB32);
        const auto g = env()->grid(regionId);
        const QRect box = QRect(g->x0, g->y0, g->width, g->height).adjusted(-3, -3, 3, 3);
        int n = 0;
        for (int y = 0; y < photo.height(); ++y)
            for (int x = 0; x < photo.width(); ++x)
                if (!box.contains(x, y) && photo.pixel(x, y) != shownImage.pixel(x, y))
                    ++n;
        return n;
    }

    QPoint paletteView(PaletteKind kind, Vec2 uv) const { return palettes()->toWidget(kind, uv).toPoint(); }
    void dragPalette(PaletteKind kind, const std::vector<Vec2> &uvs)
    {
        QTest::mousePress(palettes(), Qt::LeftButton, {}, paletteView(kind, uvs.front()));
        for (size_t k = 1; k < uvs.size(); ++k)
            QTest::mouseMove(palettes(), paletteView(kind, uvs[k]));
        QTest::mouseRelease(palettes(), Qt::LeftButton, {}, paletteView(kind, uvs.back()));
    }

    static std::vector<QPointF> circle(QPointF c, double r, int n)
    {
        std::vector<QPointF> pts;
        for (int k = 0; k <= n; ++k) {
            const double a = 2 * M_PI * k / n;
            pts.push_back(c + QPointF(r * std::cos(a), r * std::sin(a)));
        }
        return pts;
    }
    static std::vector<QPointF> line(QPointF a, QPointF b, int n)
    {
        std::vector<QPointF> pts;
        for (int k = 0; k <= n; ++k)
            pts.push_back(a + (b - a) * (double(k) / n));
        return pts;
    }
    static std::vector<Vec2> paletteLine(Vec2 a, Vec2 b, int n)
    {
        std::vector<Vec2> pts;
        for (int k = 0; k <= n; ++k)
            pts.push_back(a + (double(k) / n) * (b - a));
        return pts;
    }
};

/// Largest distance from the points of `line` to the segment a-b.
double maxDistanceToSegment(const Polyline &line, Vec2 a, Vec2 b);

} // namespace ts::test
