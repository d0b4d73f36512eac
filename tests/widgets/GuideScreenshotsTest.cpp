// The user guide's walk-through (docs/guide.md), done in the real editor
// window on the demo photo with the mouse and the keyboard: outline the ball
// and the can with magnetic outlines, name them, place the ball on the convex
// palette, shape the can with normal strokes, split its lid off with a gap
// and a far side, paste textures, move, rotate and scale one, pin a texture
// point, give the ball perspective, export through the Export dialog, and
// look at the normals, the distortion and Photo's light. Each step's effect
// on the document (and on the pipeline's normals and depth) is checked, and
// the pictures the guide shows are taken on the way: guide-NN-name.png (panels
// and dialogs) or .jpg (mostly photo) in $TEXSKETCH_GUIDE_IMAGES
// (packaging/dev.sh guide-images: docs/images), else in a scratch folder.
// Then the guide and the pictures are checked against each other: the guide
// shows every picture taken here and only those, and each is in docs/images.

#include "SketchingHarness.h"

#include "mainwindow/ExportDialog.h"
#include "panels/DepthPanel.h"
#include "textures/TexturePointView.h"

#include <QActionGroup>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QRegularExpression>
#include <QTabBar>
#include <QTextBrowser>
#include <QTimer>

namespace ts::test {

namespace {

/// The demo photo (resources/demo/make_demo_image.py): a ball of radius 150
/// at (300, 330); a can of radius 95 about x = 640, its lid an ellipse of
/// half-height 23.75 about y = 190, its bottom rim 23.75 below y = 420.
constexpr double kBallX = 300, kBallY = 330, kBallR = 150;
constexpr double kCanX = 640, kCanTop = 190, kCanBottom = 420, kCanR = 95, kRim = 23.75;

/// The y of the front rim of the can's lid at x.
double rimY(double x)
{
    const double u = (x - kCanX) / kCanR;
    return kCanTop + kRim * std::sqrt(std::max(0.0, 1.0 - u * u));
}

/// The pictures the guide shows: "](images/NAME)".
QStringList guideImages()
{
    QFile file(QStringLiteral(TEXSKETCH_GUIDE));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QString text = QString::fromUtf8(file.readAll());
    QStringList out;
    static const QRegularExpression link(QStringLiteral(R"(\]\(images/([^)\s]+)\))"));
    for (auto it = link.globalMatch(text); it.hasNext();)
        out << it.next().captured(1);
    return out;
}

struct GuideScreenshots : Sketching {
    QTemporaryDir scratch;
    QString out;
    QStringList written; ///< the pictures taken, file names
    QString ball, can; ///< region ids

    /// The widest picture: it fits Help ▸ User Guide's window (760 pixels wide).
    static constexpr int kMaxWidth = 720;
    static constexpr qint64 kMaxBytes = 250 * 1024;

    GuideScreenshots()
    {
        out = qEnvironmentVariable("TEXSKETCH_GUIDE_IMAGES");
        if (out.isEmpty())
            out = scratch.path();
        window.resize(1600, 1000);
        QCoreApplication::processEvents();
    }

    QDockWidget *dock(const char *name) const { return window.findChild<QDockWidget *>(QLatin1String(name)); }
    /// A widget's rectangle in the window.
    QRect inWindow(const QWidget *w) const { return QRect(w->mapTo(&window, QPoint(0, 0)), w->size()); }
    /// An image rectangle's place in the window (clipped to the canvas).
    QRect onCanvas(QRectF image) const
    {
        const QWidget *vp = canvas()->viewport();
        const QRect r(vp->mapTo(&window, view(image.topLeft())), vp->mapTo(&window, view(image.bottomRight())));
        return r.intersected(inWindow(vp));
    }
    QImage grab(QRect r = {})
    {
        QCoreApplication::processEvents();
        return window.grab(r.isNull() ? QRect(QPoint(0, 0), window.size()) : r).toImage();
    }
    QImage grabCanvas(QRectF image) { return grab(onCanvas(image)); }
    QImage grabDock(const char *name) { return grab(inWindow(dock(name))); }
    /// The Shape Palettes panel down to the convex palette's name.
    QImage grabConvexPalette()
    {
        const QRect all = inWindow(dock("paletteDock"));
        const QRectF disc = palettes()->discRect(PaletteKind::Convex);
        const int bottom = palettes()->mapTo(&window, QPoint(0, int(disc.bottom()) + 30)).y();
        return grab(QRect(all.topLeft(), QPoint(all.right(), bottom)));
    }

    /// Keeps a picture as guide-NAME.png (PNG: panels and dialogs) or
    /// guide-NAME.jpg (JPEG: mostly photo), no wider than kMaxWidth.
    void picture(const char *name, QImage image, const char *format = "png")
    {
        ASSERT_FALSE(image.isNull()) << name;
        if (image.width() > kMaxWidth)
            image = image.scaledToWidth(kMaxWidth, Qt::SmoothTransformation);
        image = image.convertToFormat(QImage::Format_RGB888);
        const QString file = QStringLiteral("guide-%1.%2").arg(QLatin1String(name), QLatin1String(format));
        const QString path = QDir(out).filePath(file);
        const bool png = QLatin1String(format) == QLatin1String("png");
        ASSERT_TRUE(image.save(path, format, png ? 0 : 90)) << path.toStdString();
        EXPECT_LT(QFileInfo(path).size(), kMaxBytes) << file.toStdString() << " is too large for the guide";
        written << file;
    }
    void photo(const char *name, const QImage &image) { picture(name, image, "jpg"); }
    /// Two pictures side by side on the canvas's grey.
    static QImage sideBySide(const QImage &a, const QImage &b)
    {
        QImage both(a.width() + 12 + b.width(), std::max(a.height(), b.height()), QImage::Format_RGB32);
        both.fill(QColor(0x3c, 0x3c, 0x3c));
        QPainter p(&both);
        p.drawImage(0, (both.height() - a.height()) / 2, a);
        p.drawImage(a.width() + 12, (both.height() - b.height()) / 2, b);
        return both;
    }
    /// Two pictures one above the other.
    static QImage above(const QImage &a, const QImage &b)
    {
        QImage both(std::max(a.width(), b.width()), a.height() + 12 + b.height(), QImage::Format_RGB32);
        both.fill(QColor(0x3c, 0x3c, 0x3c));
        QPainter p(&both);
        p.drawImage((both.width() - a.width()) / 2, 0, a);
        p.drawImage((both.width() - b.width()) / 2, a.height() + 12, b);
        return both;
    }

    QListWidgetItem *regionItem(const QString &id) const
    {
        QListWidget *list = window.regionsPanel()->list();
        const QString name = QString::fromStdString(doc()->region(id)->name);
        for (int row = 0; row < list->count(); ++row)
            if (list->item(row)->text() == name)
                return list->item(row);
        return nullptr;
    }
    /// Clicks a region's name in the Regions panel.
    void chooseRegion(const QString &id)
    {
        QListWidget *list = window.regionsPanel()->list();
        QListWidgetItem *item = regionItem(id);
        ASSERT_NE(item, nullptr);
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
        ASSERT_EQ(env()->currentRegion(), id);
    }
    /// Renames a region in place: select its name, F2, type, Enter.
    void rename(const QString &id, const QString &name)
    {
        QListWidget *list = window.regionsPanel()->list();
        QListWidgetItem *item = regionItem(id);
        ASSERT_NE(item, nullptr);
        const QPoint at = list->visualItemRect(item).center();
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, at);
        QTest::keyClick(list, Qt::Key_F2);
        // The open editor (one closed before may wait to be deleted).
        QLineEdit *editor = nullptr;
        for (QLineEdit *e : list->viewport()->findChildren<QLineEdit *>())
            if (e->isVisible())
                editor = e;
        ASSERT_NE(editor, nullptr);
        QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(editor, name);
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        EXPECT_EQ(doc()->region(id)->name, name.toStdString());
    }
    /// Points on a circle, counter-clockwise from angle a0 (degrees, y up).
    static std::vector<QPointF> around(QPointF c, double r, double a0, int n)
    {
        std::vector<QPointF> pts;
        for (int k = 0; k < n; ++k) {
            const double a = (a0 + 360.0 * k / n) * M_PI / 180.0;
            pts.push_back(c + r * QPointF(std::cos(a), -std::sin(a)));
        }
        return pts;
    }
    int pixels(const QString &id) const { return env()->grid(id)->pixelCount; }
    QAction *action(const char *name) const { return window.findChild<QAction *>(QLatin1String(name)); }
    void trigger(const char *name)
    {
        ASSERT_NE(action(name), nullptr) << name;
        action(name)->trigger();
    }
    /// A canvas picture with View ▸ Show Normals on.
    QImage withNormals(QRectF image)
    {
        action("actionShowNormals")->setChecked(true);
        idle();
        const QImage shot = grabCanvas(image);
        action("actionShowNormals")->setChecked(false);
        return shot;
    }
    /// A canvas picture with View ▸ Show Result Only on.
    QImage resultOnly(QRectF image)
    {
        action("showResultOnly")->setChecked(true);
        const QImage shot = grabCanvas(image);
        action("showResultOnly")->setChecked(false);
        return shot;
    }
    /// The mean depth difference between the lid and the side of the can
    /// across its split: over every pair of neighbouring pixels, one on the
    /// lid and one on the side (the links the split cuts), depth of the lid's
    /// pixel minus depth of the side's.
    double lidBehindSide() const
    {
        const RegionResult *r = window.pipeline()->result(can);
        if (!r || !r->depth || !r->grid)
            return std::nan("");
        const RegionGrid &g = *r->grid;
        const DepthMap &d = *r->depth;
        auto label = [&](int i, int j) { return g.label[size_t(g.index(i, j))]; };
        auto depthAt = [&](int i, int j) { return double(d.at(g.x0 + i - d.x0, g.y0 + j - d.y0)); };
        const int lid = label(int(kCanX) - g.x0, int(kCanTop) - g.y0), side = label(int(kCanX) - g.x0, 300 - g.y0);
        double sum = 0;
        int links = 0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                for (const auto &[di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
                    if (i + di >= g.width || j + dj >= g.height)
                        continue;
                    const int a = label(i, j), b = label(i + di, j + dj);
                    if (a == lid && b == side)
                        sum += depthAt(i, j) - depthAt(i + di, j + dj);
                    else if (a == side && b == lid)
                        sum += depthAt(i + di, j + dj) - depthAt(i, j);
                    else
                        continue;
                    ++links;
                }
        return links > 0 ? sum / links : std::nan("");
    }
    /// Numbered badges on a window picture, each at a point of the window,
    /// the picture scaled by `scale`.
    static void badges(QImage &image, const std::vector<QPoint> &at, double scale)
    {
        QPainter p(&image);
        p.setRenderHint(QPainter::Antialiasing);
        QFont font = p.font();
        font.setBold(true);
        font.setPixelSize(15);
        p.setFont(font);
        for (size_t k = 0; k < at.size(); ++k) {
            const QRectF disc(QPointF(at[k]) * scale - QPointF(12, 12), QSizeF(24, 24));
            p.setPen(QPen(QColor(40, 40, 40), 2.0));
            p.setBrush(QColor(255, 200, 40));
            p.drawEllipse(disc);
            p.setPen(QColor(20, 20, 20));
            p.drawText(disc, Qt::AlignCenter, QString::number(k + 1));
        }
    }
};

} // namespace

TEST_F(GuideScreenshots, DemoWalkThrough)
{
    // ---- Open the demo photo (File ▸ New from Image…).
    ASSERT_TRUE(window.openFile(QStringLiteral(TEXSKETCH_DEMO_PHOTO))) << errors.join('\n').toStdString();
    ASSERT_EQ(doc()->imageWidth(), 960);
    ASSERT_EQ(doc()->imageHeight(), 640);
    setMagnetic(true); // as a new user finds it
    ASSERT_TRUE(waitForEdges());
    {
        // The window's parts, numbered as the guide names them, at a
        // laptop's size.
        window.resize(1280, 800);
        canvas()->fitToWindow();
        QImage shot = grab().scaledToWidth(kMaxWidth, Qt::SmoothTransformation);
        auto title = [&](const char *name) {
            const QRect r = inWindow(dock(name));
            return QPoint(r.right() - 60, r.top() + 10); // left of the title bar's buttons
        };
        QWidget *lastTool = window.findChild<QWidget *>(QStringLiteral("snapDistance"));
        // The tabs of Texture Transform and Depth, under their docks.
        const QRect transform = inWindow(dock("textureTransformDock"));
        QRect tabs;
        for (const QTabBar *bar : window.findChildren<QTabBar *>())
            if (bar->isVisible() && inWindow(bar).left() < transform.center().x()
                && inWindow(bar).right() > transform.left() && inWindow(bar).top() >= transform.bottom())
                tabs = inWindow(bar);
        ASSERT_FALSE(tabs.isNull());
        const QPoint photoCorner = canvas()->viewport()->mapTo(&window, view({0, 0}));
        badges(shot,
               {QPoint(inWindow(lastTool).right() + 24, inWindow(lastTool).center().y()), title("paletteDock"),
                photoCorner + QPoint(28, 28), title("regionsDock"), title("historyDock"), title("texturesDock"),
                QPoint(tabs.right() + 24, tabs.center().y())},
               double(kMaxWidth) / window.width());
        photo("01-window", shot);
        window.resize(1600, 1000);
        window.resizeDocks({dock("regionsDock")}, {400}, Qt::Horizontal);
        QCoreApplication::processEvents();
    }
    // The Depth panel's markers stay off until the Depth step.
    auto *depth = window.findChild<DepthPanel *>();
    ASSERT_NE(depth, nullptr);
    depth->markersBox()->setChecked(false);
    // View ▸ Actual Pixels, the objects in the middle.
    canvas()->resetZoom();
    canvas()->centerOn(QPointF(445, 320));

    // ---- Outline the ball: eight clicks on its edge, the live wire between them.
    useTool(QStringLiteral("silhouette"));
    const auto ballClicks = around({kBallX, kBallY}, kBallR + 4, 90, 8);
    for (size_t k = 0; k < 6; ++k)
        clickCanvas(ballClicks[k]);
    QTest::mouseMove(canvas()->viewport(), view(ballClicks[6]));
    const QRectF ballBox(kBallX - 170, kBallY - 170, 340, 340);
    photo("02-live-wire", grabCanvas(ballBox));
    clickCanvas(ballClicks[6]);
    clickCanvas(ballClicks[7]);
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 1u);
    ball = QString::fromStdString(project().regions[0].id);
    EXPECT_NEAR(pixels(ball), M_PI * kBallR * kBallR, 0.02 * M_PI * kBallR * kBallR);
    EXPECT_EQ(doc()->region(ball)->blend.shading, 0.7); // Photo's light of a new region

    // ---- The can: its corners and the middles of its rims.
    const std::vector<QPointF> canClicks = {{kCanX - kCanR, kCanTop},   {kCanX, kCanTop - kRim},
                                            {kCanX + kCanR, kCanTop},   {kCanX + kCanR, kCanBottom},
                                            {kCanX, kCanBottom + kRim}, {kCanX - kCanR, kCanBottom}};
    for (const QPointF &p : canClicks)
        clickCanvas(p);
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 2u);
    can = QString::fromStdString(project().regions[1].id);
    const double canArea = 2 * kCanR * (kCanBottom - kCanTop) + M_PI * kCanR * kRim;
    EXPECT_NEAR(pixels(can), canArea, 0.03 * canArea);
    rename(ball, QStringLiteral("Ball"));
    rename(can, QStringLiteral("Can"));
    const QRectF bothBox(130, 150, 630, 340);
    photo("03-outlines", grabCanvas(bothBox));
    picture("04-regions", grabDock("regionsDock"));

    // ---- The ball on the convex palette: one click in its middle.
    chooseRegion(ball);
    dragPalette(PaletteKind::Convex, {{0.0, 0.0}});
    ASSERT_EQ(doc()->region(ball)->placements.size(), 1u);
    {
        const Placement &pl = doc()->region(ball)->placements[0];
        EXPECT_EQ(pl.palette, PaletteKind::Convex);
        EXPECT_FALSE(pl.seed.has_value()); // the whole ball
        EXPECT_NEAR(pl.anchor.x, kBallX, 1.0);
        EXPECT_NEAR(pl.anchor.y, kBallY, 1.0);
        EXPECT_NEAR(pl.scale * 2 * kBallR, 1.9, 0.03); // the outline fills most of the palette
    }
    idle();
    // A ball: its middle faces the viewer, its sides face out.
    EXPECT_GT(normalAt(ball, {kBallX, kBallY}).z, 0.95);
    EXPECT_LT(normalAt(ball, {kBallX - 120, kBallY}).x, -0.7);
    EXPECT_GT(normalAt(ball, {kBallX, kBallY - 120}).y, 0.7);
    photo("05-placement", sideBySide(grabConvexPalette(), withNormals(ballBox)));

    // ---- Normal strokes across the can's side, each paired with a
    //      level path through the convex palette's middle.
    useTool(QStringLiteral("stroke"));
    const double x0 = kCanX - kCanR + 6, x1 = kCanX + kCanR - 6;
    const double u0 = (x0 - kCanX) / kCanR, u1 = (x1 - kCanX) / kCanR;
    const QRectF canBox(kCanX - 120, kCanTop - 45, 240, 300);
    for (int k = 0; k < 2; ++k) {
        const double y = k == 0 ? 290 : 380;
        dragCanvas(line({x0, y}, {x1, y}, 30));
        ASSERT_TRUE(env()->pendingStroke().has_value());
        EXPECT_EQ(doc()->region(can)->strokes.size(), size_t(k)); // waits for its partner
        if (k == 0) {
            QTest::mouseMove(palettes(), paletteView(PaletteKind::Convex, {u0, 0.0}));
            photo("06-stroke-waiting", sideBySide(grabDock("paletteDock"), grabCanvas(canBox)));
        }
        dragPalette(PaletteKind::Convex, paletteLine({u0, 0.0}, {u1, 0.0}, 25));
        ASSERT_EQ(doc()->region(can)->strokes.size(), size_t(k + 1));
        EXPECT_FALSE(env()->pendingStroke().has_value());
    }
    idle();
    // A cylinder: the side turns from left to right and never up or down.
    for (double x : {580.0, 640.0, 700.0}) {
        const Normal got = normalAt(can, {x, 330}), want = convexNormal((x - kCanX) / kCanR, 0.0);
        EXPECT_NEAR(got.x, want.x, 0.06) << x;
        EXPECT_NEAR(got.y, want.y, 0.06) << x;
        EXPECT_NEAR(got.z, want.z, 0.06) << x;
    }
    photo("07-strokes", sideBySide(grabConvexPalette(), withNormals(canBox)));

    // ---- Split the lid off along its front rim, magnetically, zoomed in.
    canvas()->setZoom(2.0);
    canvas()->centerOn(QPointF(kCanX, kCanTop + 20));
    useTool(QStringLiteral("split"));
    const std::vector<QPointF> splitClicks = {{kCanX - kCanR - 8, kCanTop},
                                              {kCanX - 50, rimY(kCanX - 50)},
                                              {kCanX, rimY(kCanX)},
                                              {kCanX + 50, rimY(kCanX + 50)},
                                              {kCanX + kCanR + 8, kCanTop}};
    for (const QPointF &p : splitClicks)
        clickCanvas(p);
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(doc()->region(can)->splits.size(), 1u);
    EXPECT_EQ(buildRegionGrid(*doc()->region(can), 960, 640).subregionCount, 2);
    for (const Vec2 &p : doc()->region(can)->splits[0].points)
        if (std::abs(p.x - kCanX) < kCanR - 5) {
            EXPECT_NEAR(p.y, rimY(p.x), 2.5) << p.x; // on the rim
        }

    // The lid's own stroke: it faces up, the top of the palette.
    useTool(QStringLiteral("stroke"));
    dragCanvas(line({kCanX - 55, kCanTop - 2}, {kCanX + 55, kCanTop - 2}, 20));
    dragPalette(PaletteKind::Convex, paletteLine({-0.06, 0.96}, {0.06, 0.96}, 6));
    ASSERT_EQ(doc()->region(can)->strokes.size(), 3u);
    idle();
    EXPECT_GT(normalAt(can, {kCanX, kCanTop}).y, 0.9);
    EXPECT_LT(std::abs(normalAt(can, {kCanX, 300}).y), 0.1); // the side stays level
    const double behindWithoutGap = lidBehindSide();

    // The lid lies behind the rim: Shift-click it, then a gap of 3 px.
    useTool(QStringLiteral("split"));
    const QPointF farClick(kCanX + 0.5, kCanTop - 7.5);
    clickCanvas(farClick, Qt::ShiftModifier);
    ASSERT_TRUE(doc()->region(can)->splits[0].far.has_value());
    EXPECT_NEAR(doc()->region(can)->splits[0].far->x, farClick.x(), 0.5);
    EXPECT_NEAR(doc()->region(can)->splits[0].far->y, farClick.y(), 0.5);
    EXPECT_EQ(doc()->region(can)->splits[0].gap, 10.0); // the first gap the tool gives
    ASSERT_NE(gapBox(), nullptr);
    typeInto(gapBox(), QStringLiteral("3"));
    EXPECT_EQ(doc()->region(can)->splits[0].gap, 3.0);
    idle();
    // Along the rim, the lid is now 3 px further than the side it touches.
    const double behindWithGap = lidBehindSide();
    EXPECT_NEAR(behindWithGap, 3.0, 0.25) << "without the gap: " << behindWithoutGap;
    EXPECT_GT(std::abs(behindWithGap - behindWithoutGap), 0.5) << behindWithoutGap;
    canvas()->setFocus();
    photo("08-split", above(grabCanvas({kCanX - 115, kCanTop - 40, 230, 120}), grabDock("regionsDock")));

    // ---- How it works: the normals, as clay and as colours.
    canvas()->resetZoom();
    canvas()->centerOn(QPointF(445, 320));
    useTool(QStringLiteral("select"));
    env()->setSelection({});
    photo("16-normals-clay", withNormals(bothBox));
    QAction *clay = action("actionClay");
    for (QAction *a : clay->actionGroup()->actions())
        if (a != clay)
            a->trigger();
    photo("17-normals-colours", withNormals(bothBox));
    clay->trigger();

    // ---- Textures: the checker dropped on the ball, bricks on the can.
    EXPECT_TRUE(dropTexture(QStringLiteral("checker"), {kBallX - 30, kBallY - 30}));
    ASSERT_TRUE(doc()->region(ball)->texture.has_value());
    EXPECT_EQ(doc()->region(ball)->texture->id, "checker");
    EXPECT_NEAR(doc()->region(ball)->texture->pinImage.x, kBallX - 30, 0.5);
    EXPECT_NEAR(doc()->region(ball)->texture->pinImage.y, kBallY - 30, 0.5);
    EXPECT_TRUE(dropTexture(QStringLiteral("bricks"), {kCanX, 320}));
    ASSERT_TRUE(doc()->region(can)->texture.has_value());
    EXPECT_EQ(doc()->region(can)->texture->id, "bricks");
    idle();
    {
        const QImage photoPixels = doc()->baseQImage().convertToFormat(QImage::Format_ARGB32);
        EXPECT_GT(differingInRegion(ball, photoPixels, shown()), pixels(ball) * 3 / 4);
        EXPECT_GT(differingInRegion(can, photoPixels, shown()), pixels(can) / 2);
    }
    photo("09-textures", above(grabCanvas(bothBox), grabDock("texturesDock")));

    // ---- The Texture tool on the ball: move, rotate, scale.
    chooseRegion(ball);
    useTool(QStringLiteral("texture"));
    ASSERT_NE(textureTool(), nullptr);
    const TextureBinding dropped = *doc()->region(ball)->texture;
    QPointF pin, knob, handle;
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    const double zoom = canvas()->zoom();
    {
        const QPointF from = pin + QPointF(1, 1) * (22.0 / zoom);
        ASSERT_EQ(textureTool()->hitTest(from), TextureTool::Handle::Inside);
        dragCanvas(line(from, from + QPointF(20, 20), 8));
        const TextureBinding &t = *doc()->region(ball)->texture;
        EXPECT_NEAR(t.pinImage.x - dropped.pinImage.x, 20.0, 1.5 / zoom);
        EXPECT_NEAR(t.pinImage.y - dropped.pinImage.y, 20.0, 1.5 / zoom);
        EXPECT_EQ(t.rotation, dropped.rotation);
        EXPECT_EQ(t.scale, dropped.scale);
    }
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    {
        ASSERT_EQ(textureTool()->hitTest(knob), TextureTool::Handle::Rotate);
        QWidget *vp = canvas()->viewport();
        const double r = std::hypot(knob.x() - pin.x(), knob.y() - pin.y());
        auto onRing = [&](double degrees) {
            return view(pin + r * QPointF(std::cos(degrees * M_PI / 180), -std::sin(degrees * M_PI / 180)));
        };
        QTest::mousePress(vp, Qt::LeftButton, {}, view(knob));
        for (int a = 0; a <= 30; a += 5)
            QTest::mouseMove(vp, onRing(a));
        idle();
        photo("10-rotate", grabCanvas(ballBox)); // in the middle of the drag: the angle shows
        QTest::mouseRelease(vp, Qt::LeftButton, {}, onRing(30));
        EXPECT_NEAR(doc()->region(ball)->texture->rotation, 30.0, 1.5);
    }
    const TextureBinding rotated = *doc()->region(ball)->texture;
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    ASSERT_EQ(textureTool()->hitTest(handle), TextureTool::Handle::Scale);
    dragCanvas(line(handle, pin + 1.5 * (handle - pin), 10)); // 1.5 times as far from the pin
    {
        const TextureBinding &t = *doc()->region(ball)->texture;
        EXPECT_NEAR(t.scale / rotated.scale, 1 / 1.5, 0.03); // the tiles look 1.5 times larger
        EXPECT_EQ(t.pinImage, rotated.pinImage);
        EXPECT_EQ(t.rotation, rotated.rotation);
    }
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Scale texture"));
    idle();
    picture("11-transform-panel", grabDock("textureTransformDock"));

    // ---- Pinpoint: a corner of a brick on the front of the can.
    chooseRegion(can);
    TexturePointView *pv = window.texturePanel()->pointView();
    ASSERT_FALSE(pv->image().isNull());
    const QPointF corner(pv->image().width() * 0.5, pv->image().height() * 0.25);
    QTest::mouseClick(pv, Qt::LeftButton, {}, pv->toWidget(corner).toPoint());
    ASSERT_TRUE(pv->chosenPoint().has_value());
    const QPointF chosen = *pv->chosenPoint();
    picture("12-pinpoint", grabDock("texturesDock"));
    clickCanvas({kCanX + 0.5, 300.5});
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Pin texture"));
    EXPECT_NEAR(doc()->region(can)->texture->pinTexture.x, chosen.x(), 1e-6);
    EXPECT_NEAR(doc()->region(can)->texture->pinTexture.y, chosen.y(), 1e-6);
    EXPECT_NEAR(doc()->region(can)->texture->pinImage.x, kCanX + 0.5, 0.5);
    EXPECT_NEAR(doc()->region(can)->texture->pinImage.y, 300.5, 0.5);
    idle();

    // ---- How it works: the texture's distortion.
    useTool(QStringLiteral("select"));
    env()->setSelection({});
    action("actionShowDistortion")->setChecked(true);
    idle();
    ASSERT_TRUE(window.pipeline()->result(ball)->distortion);
    photo("18-distortion", grabCanvas(bothBox));
    action("actionShowDistortion")->setChecked(false);

    // ---- Depth: perspective for the ball, nearest ×1 and furthest ×2.
    chooseRegion(ball);
    idle();
    const QImage flat = resultOnly(ballBox), flatShown = shown();
    dock("depthDock")->raise();
    QCoreApplication::processEvents();
    canvas()->centerOn(QPointF(445, 320)); // the Depth tab is wider: the canvas narrows
    depth->markersBox()->setChecked(true);
    ASSERT_FALSE(depth->perspectiveBox()->isChecked());
    depth->perspectiveBox()->click();
    ASSERT_TRUE(doc()->region(ball)->depth.has_value());
    typeInto(depth->furthestBox(), QStringLiteral("1.5"));
    EXPECT_DOUBLE_EQ(doc()->region(ball)->depth->nearest, 1.0);
    EXPECT_DOUBLE_EQ(doc()->region(ball)->depth->furthest, 1.5);
    idle();
    {
        const DepthExtremes &e = window.pipeline()->result(ball)->depth->extremes;
        ASSERT_TRUE(e.valid);
        // The nearest point is the middle of the ball, the furthest on its outline.
        EXPECT_LT(std::hypot(e.nearestPoint.x - kBallX, e.nearestPoint.y - kBallY), 15.0);
        EXPECT_GT(std::hypot(e.furthestPoint.x - kBallX, e.furthestPoint.y - kBallY), kBallR - 10);
        // As deep as the sphere the placement describes: the outline at 0.95
        // of the palette's radius.
        const double s = doc()->region(ball)->placements[0].scale * kBallR, radius = kBallR / s;
        EXPECT_NEAR(e.furthestDepth - e.nearestDepth, radius * (1 - std::sqrt(1 - s * s)), 0.1 * kBallR);
        ASSERT_EQ(canvas()->markers().size(), 4); // two rings and their labels
    }
    const QImage deep = resultOnly(ballBox);
    EXPECT_GT(differingInRegion(ball, flatShown, shown()), pixels(ball) / 4);
    photo("13-depth", sideBySide(grabDock("depthDock"), grabCanvas(ballBox.adjusted(0, 0, 55, 0))));
    photo("14-perspective", sideBySide(flat, deep));

    // ---- Export: the dialog, for layers; then a flattened picture and maps.
    const QString psd = dir.filePath(QStringLiteral("demo.psd"));
    bool dialogSeen = false;
    QTimer::singleShot(0, [&] {
        ExportDialog *dialog = nullptr;
        for (QWidget *w : QApplication::topLevelWidgets())
            if (auto *d = qobject_cast<ExportDialog *>(w); d && d->isVisible())
                dialog = d;
        ASSERT_NE(dialog, nullptr);
        dialogSeen = true;
        dialog->setKind(ExportRequest::Kind::Layered);
        // The folder shown is a reader's, not the test's scratch folder.
        dialog->setPath(QStringLiteral("/home/me/Pictures/demo.psd"));
        QCoreApplication::processEvents();
        picture("15-export", dialog->grab().toImage());
        dialog->setPath(psd);
        dialog->accept();
    });
    trigger("actionExport");
    EXPECT_TRUE(dialogSeen);
    {
        const Subimages layers = readSubimages(psd);
        EXPECT_EQ(layers.count, 4) << layers.error; // merged, photo, ball, can
        EXPECT_EQ(layers.first, QSize(960, 640));
    }
    {
        ExportRequest flat;
        flat.path = dir.filePath(QStringLiteral("demo.png"));
        ASSERT_TRUE(window.runExportWithProgress(flat)) << errors.join('\n').toStdString();
        const QImage exported = QImage(flat.path).convertToFormat(QImage::Format_ARGB32);
        EXPECT_EQ(exported.size(), QSize(960, 640));
        // The picture as shown: textured, and the texture as on the canvas.
        EXPECT_GT(differingInRegion(ball, doc()->baseQImage().convertToFormat(QImage::Format_ARGB32), exported),
                  pixels(ball) * 3 / 4);
        EXPECT_LT(differingInRegion(ball, shown(), exported), pixels(ball) / 1000);
        ExportRequest maps;
        maps.kind = ExportRequest::Kind::Maps;
        maps.regionId = ball.toStdString();
        maps.maps = {{dir.filePath(QStringLiteral("demo-ball-normals.exr")), MapKind::Normals},
                     {dir.filePath(QStringLiteral("demo-ball-depth.exr")), MapKind::Depth}};
        ASSERT_TRUE(window.runExportWithProgress(maps)) << errors.join('\n').toStdString();
        for (const auto &[file, kind] : maps.maps) {
            const Subimages map = readSubimages(file);
            EXPECT_EQ(map.count, 1) << map.error;
            EXPECT_EQ(map.first, QSize(960, 640));
        }
    }

    // ---- How it works: the result alone.
    useTool(QStringLiteral("select"));
    env()->setSelection({});
    photo("19-result", resultOnly(bothBox));

    // ---- Troubleshooting: Photo's light, 0 % (a sticker) and 70 %.
    chooseRegion(ball);
    const QImage lit = resultOnly(ballBox), litShown = shown();
    typeInto(window.regionsPanel()->shadingBox(), QStringLiteral("0"));
    EXPECT_EQ(doc()->region(ball)->blend.shading, 0.0);
    idle();
    const QImage sticker = resultOnly(ballBox);
    EXPECT_GT(differingInRegion(ball, litShown, shown()), pixels(ball) / 2);
    photo("20-photos-light", sideBySide(sticker, lit));
    EXPECT_TRUE(errors.isEmpty()) << errors.join('\n').toStdString();

    // ---- The guide shows every picture taken here, and only those.
    const QStringList shownByGuide = guideImages();
    ASSERT_FALSE(shownByGuide.isEmpty()) << TEXSKETCH_GUIDE;
    for (const QString &file : written)
        EXPECT_TRUE(shownByGuide.contains(file))
            << file.toStdString() << " is taken, but docs/guide.md does not show it";
    const QDir images(QStringLiteral(TEXSKETCH_GUIDE_IMAGES_DIR));
    for (const QString &file : shownByGuide)
        EXPECT_TRUE(images.exists(file)) << "docs/guide.md shows images/" << file.toStdString()
                                         << ", which is not in docs/images";
    for (const QString &file : images.entryList({QStringLiteral("guide-*")}, QDir::Files))
        EXPECT_TRUE(written.contains(file))
            << "docs/images/" << file.toStdString() << " is no longer taken by this test: remove it";
}

// Help ▸ User Guide shows the guide from the resources, with every picture
// it names (app/CMakeLists.txt puts them there).
TEST_F(Sketching, HelpUserGuideShowsEveryPictureOfTheGuide)
{
    QAction *help = window.findChild<QAction *>(QStringLiteral("userGuide"));
    ASSERT_NE(help, nullptr);
    help->trigger();
    auto *browser = window.findChild<QTextBrowser *>(QStringLiteral("userGuideBrowser"));
    ASSERT_NE(browser, nullptr);
    EXPECT_TRUE(browser->isVisible());
    EXPECT_TRUE(browser->toPlainText().startsWith(QStringLiteral("TexSketch user guide")))
        << browser->toPlainText().left(80).toStdString();
    const QStringList pictures = guideImages();
    ASSERT_FALSE(pictures.isEmpty());
    for (const QString &file : pictures) {
        const QVariant data =
            browser->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("images/") + file));
        const QImage image = data.canConvert<QImage>() ? data.value<QImage>() : QImage::fromData(data.toByteArray());
        EXPECT_FALSE(image.isNull()) << file.toStdString()
                                     << " is not in the resources: rebuild, or extend the glob in app/CMakeLists.txt";
    }
}

} // namespace ts::test
