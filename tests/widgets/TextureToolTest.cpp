// The texture controls as a new user meets them on the demo project (a ball
// with a checker texture): the Texture tool's rotate, scale and move handles
// and modifier shortcuts, the pinpoint from the texture panel, the numeric
// fields, and the depth panel's sliders with the nearest/furthest markers.
// Each edit is one undo entry; rotation and scale touch only the uv transform.

#include "SketchingHarness.h"

#include "geometry/RegionGrid.h"
#include "panels/DepthPanel.h"
#include "panels/RegionsPanel.h"
#include "panels/TextureTransformPanel.h"
#include "textures/TexturePanel.h"
#include "textures/TexturePointView.h"
#include "tools/TextureTool.h"
#include "worker/DocumentPipeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QTemporaryDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QApplication>
#include <QWheelEvent>

namespace ts::test {

namespace {

const QString kDemoProject = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
const QString kBall = QStringLiteral("ball");

struct TextureControls : Sketching {
    std::vector<ChangeEvent> events;

    TextureControls()
    {
        EXPECT_TRUE(window.openFile(kDemoProject)) << errors.join('\n').toStdString();
        canvas()->fitToWindow();
        QCoreApplication::processEvents();
        idle();
        QObject::connect(doc(), &Document::changed, &window, [this](const ChangeEvent &e) { events.push_back(e); });
    }

    TextureTool *tool() const { return qobject_cast<TextureTool *>(canvas()->tool()); }
    const TextureBinding &texture() const { return *doc()->region(kBall)->texture; }

    /// The Texture tool on the ball, chosen by clicking it.
    void selectBall()
    {
        useTool(QStringLiteral("texture"));
        ASSERT_NE(tool(), nullptr);
        clickCanvas({230, 400});
        ASSERT_EQ(env()->currentRegion(), kBall);
    }

    /// Only RegionChanged events of the ball, all with exactly `parts`.
    void expectOnlyParts(RegionParts parts) const
    {
        ASSERT_FALSE(events.empty());
        for (const ChangeEvent &e : events) {
            EXPECT_EQ(e.type, ChangeEvent::Type::RegionChanged);
            EXPECT_EQ(e.regionId, kBall);
            EXPECT_EQ(e.parts, parts) << e.parts;
        }
    }

    std::shared_ptr<const RegionGrid> ballGrid() const { return env()->grid(kBall); }

    /// Light/dark changes of the checker along rows and columns of the ball:
    /// more changes mean more texels per pixel.
    int checkerTransitions(const QImage &img) const
    {
        const auto g = ballGrid();
        int n = 0;
        const auto count = [&](int i0, int j0, int di, int dj) {
            int last = -1;
            for (int i = i0, j = j0; i >= 0 && j >= 0 && i < g->width && j < g->height; i += di, j += dj) {
                if (!g->isInside(i, j))
                    continue;
                const int light = qGray(img.pixel(g->x0 + i, g->y0 + j)) > 128;
                if (last >= 0 && light != last)
                    ++n;
                last = light;
            }
        };
        // Many rows and columns, off the pin's own row and column (along a
        // checker edge the filtered texture is grey).
        for (int k = 5; k < g->height; k += 17)
            count(0, k, 1, 0);
        for (int k = 5; k < g->width; k += 17)
            count(k, 0, 0, 1);
        return n;
    }

    void wheel(QPointF at, int delta, Qt::KeyboardModifiers mods)
    {
        QWidget *vp = canvas()->viewport();
        const QPointF v = view(at);
        QWheelEvent e(v, vp->mapToGlobal(v), QPoint(), QPoint(0, delta), Qt::NoButton, mods, Qt::NoScrollPhase, false);
        QApplication::sendEvent(vp, &e);
    }
};

} // namespace

TEST_F(TextureControls, ToolHasShortcutIconAndHint)
{
    QAction *a = window.findChild<QAction *>(QStringLiteral("tool_texture"));
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->shortcut(), QKeySequence(Qt::Key_T));
    EXPECT_FALSE(a->icon().isNull());
    selectBall();
    const QString hint = window.findChild<QLabel *>(QStringLiteral("toolHint"))->text();
    EXPECT_TRUE(hint.contains(QStringLiteral("rotate"))) << hint.toStdString();
    // The handles are drawn around the pin: the preview has shapes near it.
    EXPECT_FALSE(canvas()->toolPreview().isEmpty());
    QPointF pin;
    ASSERT_TRUE(tool()->handlePositions(&pin, nullptr, nullptr));
    EXPECT_EQ(pin, QPointF(300, 330));
}

TEST_F(TextureControls, RotateHandleTurnsOnlyTheTransform)
{
    selectBall();
    idle();
    const QImage before = shown();
    const int entries = stack()->count();
    const TextureBinding start = texture();
    QPointF pin, knob;
    ASSERT_TRUE(tool()->handlePositions(&pin, &knob, nullptr));
    EXPECT_EQ(tool()->hitTest(knob), TextureTool::Handle::Rotate);
    events.clear();

    const double radius = std::hypot(knob.x() - pin.x(), knob.y() - pin.y());
    dragArc(pin, radius, 0.0, 40.0);

    EXPECT_NEAR(texture().rotation, 40.0, 1.5);
    EXPECT_EQ(texture().pinImage, start.pinImage);
    EXPECT_EQ(texture().pinTexture, start.pinTexture);
    EXPECT_EQ(texture().scale, start.scale);
    EXPECT_EQ(stack()->count(), entries + 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Rotate texture"));
    expectOnlyParts(RegionPart::TextureTransform);

    idle();
    const QImage after = shown();
    EXPECT_GT(differingInRegion(kBall, before, after), 1000);
    EXPECT_EQ(differingOutsideRegion(kBall, after), 0);

    stack()->undo();
    EXPECT_EQ(texture(), start);
    idle();
    EXPECT_EQ(differingInRegion(kBall, before, shown()), 0);
}

TEST_F(TextureControls, ShiftSnapsTheRotationTo15Degrees)
{
    selectBall();
    QPointF pin, knob;
    ASSERT_TRUE(tool()->handlePositions(&pin, &knob, nullptr));
    // -34 degrees, 3.5 from the half-way mark to -45: whole view pixels at
    // the knob's radius move the measured angle by well under that.
    dragArc(pin, std::hypot(knob.x() - pin.x(), knob.y() - pin.y()), 0.0, -34.0, Qt::ShiftModifier);
    EXPECT_DOUBLE_EQ(texture().rotation, -30.0);
}

TEST_F(TextureControls, ScaleHandleScalesOnlyTheTransform)
{
    selectBall();
    idle();
    const QImage before = shown();
    const int entries = stack()->count();
    const TextureBinding start = texture();
    QPointF pin, handle;
    ASSERT_TRUE(tool()->handlePositions(&pin, nullptr, &handle));
    EXPECT_EQ(tool()->hitTest(handle), TextureTool::Handle::Scale);
    events.clear();

    // Twice as far from the pin: the texture looks twice as large, half the texels per pixel.
    dragCanvas(line(handle, pin + 2.0 * (handle - pin), 10));

    EXPECT_NEAR(texture().scale, 0.5 * start.scale, 0.02);
    EXPECT_EQ(texture().pinImage, start.pinImage);
    EXPECT_EQ(texture().rotation, start.rotation);
    EXPECT_EQ(stack()->count(), entries + 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Scale texture"));
    expectOnlyParts(RegionPart::TextureTransform);

    idle();
    const QImage after = shown();
    EXPECT_GT(differingInRegion(kBall, before, after), 1000);
    EXPECT_LT(checkerTransitions(after), checkerTransitions(before));
    EXPECT_EQ(differingOutsideRegion(kBall, after), 0);

    stack()->undo();
    EXPECT_EQ(texture(), start);
}

TEST_F(TextureControls, DragInsideMovesThePin)
{
    selectBall();
    idle();
    const QImage before = shown();
    const int entries = stack()->count();
    const TextureBinding start = texture();
    const QPointF from = QPointF(300, 330) + QPointF(1, 1) * (22.0 / canvas()->zoom());
    ASSERT_EQ(tool()->hitTest(from), TextureTool::Handle::Inside);
    events.clear();

    dragCanvas(line(from, from + QPointF(40, 20), 8));

    const double tol = 1.5 / canvas()->zoom();
    EXPECT_NEAR(texture().pinImage.x, 340.0, tol);
    EXPECT_NEAR(texture().pinImage.y, 350.0, tol);
    EXPECT_EQ(texture().pinTexture, start.pinTexture);
    EXPECT_EQ(texture().rotation, start.rotation);
    EXPECT_EQ(stack()->count(), entries + 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Move texture"));
    for (const ChangeEvent &e : events)
        EXPECT_TRUE(e.parts & RegionPart::PinImage);

    idle();
    EXPECT_GT(differingInRegion(kBall, before, shown()), 1000);
    stack()->undo();
    EXPECT_EQ(texture(), start);
}

TEST_F(TextureControls, ModifierDragsAndWheel)
{
    selectBall();
    const TextureBinding start = texture();
    const QPointF pin(300, 330);
    const double r = 25.0 / canvas()->zoom(); // inside the ring, away from the handles

    // Ctrl+drag rotates about the pin.
    int entries = stack()->count();
    dragArc(pin, r, 0.0, 30.0, Qt::ControlModifier);
    EXPECT_NEAR(texture().rotation, 30.0, 3.0);
    EXPECT_EQ(texture().pinImage, start.pinImage);
    EXPECT_EQ(stack()->count(), entries + 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Rotate texture"));

    // Alt+drag and Ctrl+Shift+drag scale.
    entries = stack()->count();
    dragCanvasWith(line(pin + QPointF(r, 0), pin + QPointF(2 * r, 0), 6), Qt::AltModifier);
    EXPECT_NEAR(texture().scale, 0.5, 0.05);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Scale texture"));
    dragCanvasWith(line(pin + QPointF(0, 2 * r), pin + QPointF(0, r), 6), Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_NEAR(texture().scale, 1.0, 0.1);
    EXPECT_EQ(stack()->count(), entries + 2);

    // Ctrl+wheel scales: two quick steps are one entry.
    entries = stack()->count();
    const double scale = texture().scale;
    wheel(pin, 120, Qt::ControlModifier);
    wheel(pin, 120, Qt::ControlModifier);
    EXPECT_NEAR(texture().scale, scale / 1.21, 1e-9);
    EXPECT_EQ(stack()->count(), entries + 1);
    // Shift+wheel rotates.
    const double rotation = texture().rotation;
    wheel(pin, 120, Qt::ShiftModifier);
    EXPECT_NEAR(texture().rotation, rotation + 5.0, 1e-9);
    // The pin never moved, so the propagation never reran.
    EXPECT_EQ(texture().pinImage, start.pinImage);
}

TEST_F(TextureControls, PinpointFromTheTexturePanel)
{
    selectBall();
    TexturePanel *panel = window.texturePanel();
    window.regionsPanel()->setCurrentRegion(kBall);
    ASSERT_EQ(panel->currentTexture(), QStringLiteral("checker"));
    TexturePointView *pv = panel->pointView();
    ASSERT_FALSE(pv->image().isNull());
    const QImage tex = pv->image();
    const QPointF texPoint(tex.width() * 0.25, tex.height() * 0.125);
    useTool(QStringLiteral("select"));
    const int entries = stack()->count();

    QTest::mouseClick(pv, Qt::LeftButton, {}, pv->toWidget(texPoint).toPoint());
    ASSERT_TRUE(pv->chosenPoint().has_value());
    EXPECT_EQ(canvas()->tool()->id(), QStringLiteral("texture")); // the tool takes the next click
    EXPECT_TRUE(tool()->hasPendingPin());
    // One widget pixel in texels, whichever side fits the texture in the view.
    const double texTol = std::max(double(tex.width()) / pv->width(), double(tex.height()) / pv->height()) + 0.5;
    EXPECT_NEAR(pv->chosenPoint()->x(), texPoint.x(), texTol);

    clickCanvas({260, 300});
    const double tol = 1.0 / canvas()->zoom();
    EXPECT_NEAR(texture().pinImage.x, 260.0, tol);
    EXPECT_NEAR(texture().pinImage.y, 300.0, tol);
    EXPECT_NEAR(texture().pinTexture.x, texPoint.x(), texTol);
    EXPECT_NEAR(texture().pinTexture.y, texPoint.y(), texTol);
    EXPECT_EQ(stack()->count(), entries + 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Pin texture"));
    EXPECT_FALSE(tool()->hasPendingPin());

    stack()->undo();
    EXPECT_EQ(texture().pinImage, (Vec2{300, 330}));
    EXPECT_EQ(texture().pinTexture, (Vec2{0, 0}));
}

TEST_F(TextureControls, NumericFieldsPushCommandsAndFollowTheDocument)
{
    selectBall();
    auto *panel = window.findChild<TextureTransformPanel *>();
    ASSERT_NE(panel, nullptr);
    EXPECT_TRUE(panel->rotationBox()->isVisibleTo(panel));
    // The tile size: the texture's width in texels over the scale (texels
    // per pixel), so at scale 1 a tile is as many pixels as the texture is wide.
    const SharedImage pixels = doc()->textureImage(texture().id);
    ASSERT_TRUE(pixels);
    const double width = pixels->width();
    EXPECT_NEAR(panel->tileSizeBox()->value(), width / texture().scale, 0.05);
    const double startTile = panel->tileSizeBox()->value();

    events.clear();
    panel->rotationBox()->setValue(30.0);
    EXPECT_DOUBLE_EQ(texture().rotation, 30.0);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Rotate texture"));
    panel->tileSizeBox()->setValue(width / 2); // half as big: twice the texels a pixel
    panel->pinTextureS()->setValue(12.0);
    EXPECT_DOUBLE_EQ(texture().scale, 2.0);
    EXPECT_DOUBLE_EQ(texture().pinTexture.x, 12.0);
    expectOnlyParts(RegionPart::TextureTransform);

    panel->wrapBox()->setCurrentIndex(1);
    EXPECT_EQ(texture().wrap, TextureWrap::Mirror);
    panel->uvModeBox()->setCurrentIndex(1);
    EXPECT_EQ(doc()->region(kBall)->uv, UvMode::Global);

    // A pin outside the region is refused.
    const int entries = stack()->count();
    panel->pinImageX()->setValue(5.0);
    EXPECT_EQ(stack()->count(), entries);
    EXPECT_DOUBLE_EQ(panel->pinImageX()->value(), 300.0);

    // The fields follow the document: a drag on the canvas, then undo.
    for (int k = 0; k < 5; ++k)
        stack()->undo();
    EXPECT_DOUBLE_EQ(panel->rotationBox()->value(), 0.0);
    EXPECT_DOUBLE_EQ(panel->tileSizeBox()->value(), startTile);
    EXPECT_EQ(panel->uvModeBox()->currentIndex(), 0);
    EXPECT_EQ(panel->wrapBox()->currentIndex(), 0);
}

TEST_F(TextureControls, DepthSlidersChangeThePerspectiveLive)
{
    selectBall();
    idle();
    auto *depth = window.findChild<DepthPanel *>();
    ASSERT_NE(depth, nullptr);
    EXPECT_FALSE(depth->nearestSlider()->isEnabled());
    // A finer checker, so that counting its squares measures texels per pixel.
    // (Scale 4: a tile a quarter of the texture's width in pixels.)
    window.findChild<TextureTransformPanel *>()->tileSizeBox()->setValue(doc()->textureImage(texture().id)->width()
                                                                         / 4.0);
    ASSERT_DOUBLE_EQ(texture().scale, 4.0);
    idle();
    const QImage flat = shown();
    const int entries = stack()->count();

    // The nearest and furthest points are marked on the canvas.
    const RegionResult *res = window.pipeline()->result(kBall);
    ASSERT_TRUE(res && res->depth && res->depth->extremes.valid);
    ASSERT_EQ(canvas()->markers().size(), 4);
    EXPECT_TRUE(canvas()->markers()[3].label.startsWith(QStringLiteral("Nearest")));
    const auto centre = [&](int k) { return canvas()->markers()[k].points.boundingRect().center(); };
    const DepthExtremes &ex = res->depth->extremes;
    EXPECT_LT(QLineF(centre(2), QPointF(ex.nearestPoint.x, ex.nearestPoint.y)).length(), 0.1);
    EXPECT_LT(QLineF(centre(0), QPointF(ex.furthestPoint.x, ex.furthestPoint.y)).length(), 0.1);
    EXPECT_TRUE(canvas()->markers()[1].label.startsWith(QStringLiteral("Furthest")));

    depth->perspectiveBox()->click();
    ASSERT_TRUE(doc()->region(kBall)->depth.has_value());
    EXPECT_TRUE(depth->furthestSlider()->isEnabled());

    // A drag of the furthest slider: live, one entry.
    QSlider *far = depth->furthestSlider();
    far->setSliderDown(true);
    for (double ratio : {2.5, 3.0, 3.5, 4.0})
        far->setValue(DepthPanel::sliderValue(ratio));
    far->setSliderDown(false);
    EXPECT_NEAR(doc()->region(kBall)->depth->furthest, 4.0, 0.03);
    EXPECT_DOUBLE_EQ(doc()->region(kBall)->depth->nearest, 1.0);
    EXPECT_NEAR(depth->furthestBox()->value(), 4.0, 0.03);
    EXPECT_EQ(stack()->count(), entries + 2);
    idle();
    const QImage deep = shown();
    if (qEnvironmentVariableIsSet("TEXSKETCH_TEST_DUMP")) {
        flat.save(QStringLiteral("/tmp/tex-flat.png"));
        deep.save(QStringLiteral("/tmp/tex-deep.png"));
    }
    EXPECT_GT(differingInRegion(kBall, flat, deep), 1000);
    // The texture shrinks with distance: more texels per pixel.
    EXPECT_GT(checkerTransitions(deep), checkerTransitions(flat) * 11 / 10)
        << checkerTransitions(deep) << " vs " << checkerTransitions(flat);
    EXPECT_EQ(differingOutsideRegion(kBall, deep), 0);

    // Linked: the nearest slider pushes the furthest along.
    QSlider *near = depth->nearestSlider();
    near->setSliderDown(true);
    near->setValue(DepthPanel::sliderValue(4.5));
    near->setSliderDown(false);
    EXPECT_NEAR(doc()->region(kBall)->depth->nearest, 4.5, 0.05);
    EXPECT_DOUBLE_EQ(doc()->region(kBall)->depth->furthest, doc()->region(kBall)->depth->nearest);
    EXPECT_EQ(far->value(), near->value());

    // Undo each: back to no perspective, and to the flat composite.
    stack()->undo();
    EXPECT_NEAR(doc()->region(kBall)->depth->furthest, 4.0, 0.03);
    stack()->undo();
    EXPECT_DOUBLE_EQ(doc()->region(kBall)->depth->furthest, 2.0);
    stack()->undo();
    EXPECT_FALSE(doc()->region(kBall)->depth.has_value());
    EXPECT_FALSE(depth->perspectiveBox()->isChecked());
    idle();
    EXPECT_EQ(differingInRegion(kBall, flat, shown()), 0);
}

// Screenshots of the texture controls in use; each grab must differ from the
// one before. With TEXSKETCH_SCREENSHOT_DIR set (under Xvfb with
// QT_QPA_PLATFORM=xcb) the PNGs are kept there for looking at by hand.
TEST_F(TextureControls, AShortDragOfADepthSliderIsASmallChange)
{
    selectBall();
    auto *depth = window.findChild<DepthPanel *>();
    ASSERT_NE(depth, nullptr);
    for (QWidget *w = depth; w; w = w->parentWidget())
        if (auto *dock = qobject_cast<QDockWidget *>(w))
            dock->raise(); // the Depth tab in front
    depth->perspectiveBox()->click();
    ASSERT_TRUE(doc()->region(kBall)->depth.has_value());
    QSlider *far = depth->furthestSlider();
    ASSERT_TRUE(far->isVisible());
    EXPECT_GE(far->width(), 200);
    const double before = doc()->region(kBall)->depth->furthest;

    // Grab the handle and drag it 10 px to the right, as a user does.
    QStyleOptionSlider opt;
    opt.initFrom(far);
    opt.orientation = far->orientation();
    opt.minimum = far->minimum();
    opt.maximum = far->maximum();
    opt.sliderPosition = far->sliderPosition();
    opt.sliderValue = far->value();
    const QPoint handle = far->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, far).center();
    QTest::mousePress(far, Qt::LeftButton, {}, handle);
    for (int dx = 1; dx <= 10; ++dx) {
        QMouseEvent move(QEvent::MouseMove, QPointF(handle + QPoint(dx, 0)),
                         far->mapToGlobal(QPointF(handle + QPoint(dx, 0))), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(far, &move);
    }
    QTest::mouseRelease(far, Qt::LeftButton, {}, handle + QPoint(10, 0));
    const double after = doc()->region(kBall)->depth->furthest;
    EXPECT_GT(after, before); // the drag did change it
    EXPECT_LT(after / before, 1.09); // by at most 9 %: 2 becomes at most 2.18
    EXPECT_NEAR(after, depth->furthestBox()->value(), 1e-9);
}

TEST_F(TextureControls, Screenshots)
{
    QTemporaryDir scratch;
    QString out = qEnvironmentVariable("TEXSKETCH_SCREENSHOT_DIR");
    if (out.isEmpty())
        out = scratch.path();
    QDir().mkpath(out);
    window.resize(1500, 950);
    canvas()->fitToWindow();
    QImage previous;
    auto shot = [&](const char *name) {
        QCoreApplication::processEvents();
        idle();
        const QImage image = window.grab().toImage();
        ASSERT_FALSE(image.isNull()) << name;
        EXPECT_NE(image, previous) << name << " shows nothing new";
        previous = image;
        ASSERT_TRUE(image.save(out + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"))) << name;
    };
    selectBall();
    QTest::mouseMove(canvas()->viewport(), view({330, 300}));
    shot("texture-1-handles");

    // In the middle of a rotate drag: the angle shows by the knob.
    QPointF pin, knob;
    ASSERT_TRUE(tool()->handlePositions(&pin, &knob, nullptr));
    QWidget *vp = canvas()->viewport();
    QTest::mousePress(vp, Qt::LeftButton, {}, view(knob));
    const double r = std::hypot(knob.x() - pin.x(), knob.y() - pin.y());
    for (int a = 0; a <= 35; a += 5)
        QTest::mouseMove(vp, view(pin + r * QPointF(std::cos(a * M_PI / 180), -std::sin(a * M_PI / 180))));
    shot("texture-2-rotating");
    QTest::mouseRelease(vp, Qt::LeftButton, {},
                        view(pin + r * QPointF(std::cos(35 * M_PI / 180), -std::sin(35 * M_PI / 180))));

    // The pinpoint chosen on the texture preview.
    TexturePointView *pv = window.texturePanel()->pointView();
    QTest::mouseClick(pv, Qt::LeftButton, {},
                      pv->toWidget(QPointF(pv->image().width() * 0.3, pv->image().height() * 0.6)).toPoint());
    shot("texture-3-pinpoint");
    clickCanvas({250, 290});

    // Perspective on, the depth panel shown, the markers on the canvas.
    auto *depthDock = window.findChild<QDockWidget *>(QStringLiteral("depthDock"));
    ASSERT_NE(depthDock, nullptr);
    depthDock->raise();
    auto *depth = window.findChild<DepthPanel *>();
    depth->perspectiveBox()->click();
    depth->furthestSlider()->setValue(DepthPanel::sliderValue(3.0));
    shot("texture-4-depth");
}

} // namespace ts::test
