// The per-region pipeline reruns only the stages an edit made stale.

#include "pipeline/RegionPipeline.h"
#include "support/PlacedDisc.h"
#include "render/SampleTextures.h"
#include "uv/SurfaceCoords.h"
#include "uv/UvDistortion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace ts;

namespace {

Region disc(double cx, double cy, double r)
{
    Region region = test::placedDisc("disc", cx, cy, r, 64);
    return region;
}

double angleDeg(const float *a, const float *b)
{
    const double d = std::clamp(double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2], -1.0, 1.0);
    return std::acos(d) * 180.0 / M_PI;
}

} // namespace

TEST(FirstStaleStage, FollowsTheTableOfTheArchitecture)
{
    const Region a = disc(50, 50, 30);
    Region b = a;
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::UpToDate);
    b.name = "renamed";
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::UpToDate);

    b = a;
    b.silhouette[0].x += 1;
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Grid);
    b = a;
    b.splits.push_back({{{0, 50}, {100, 50}}, 0.0, std::nullopt});
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Grid);
    Region c = b;
    c.splits[0].gap = 4;
    c.splits[0].far = Vec2{50, 60};
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::Depth); // the normals stay

    b = a;
    b.strokes.push_back({{{30, 50}, {70, 50}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}});
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Normals);
    b = a;
    b.contour = true;
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Normals);
    b = a;
    b.placements[0].rotation = 10;
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Normals);

    b = a;
    b.depth = DepthRange{1, 2};
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Uv);
    b = a;
    b.texture = TextureBinding{"checker", {50, 50}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Uv);
    c = b;
    c.texture->rotation = 45;
    c.texture->scale = 2;
    c.texture->pinTexture = {3, 4};
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::UvTransform); // no propagation
    c = b;
    c.texture->pinImage = {51, 50};
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::Uv);
    c = b;
    c.texture->wrap = TextureWrap::Mirror;
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::Composite);
    c = b;
    c.blend.opacity = 0.5;
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::Composite);
    c = b;
    c.visible = false;
    EXPECT_EQ(firstStaleStage(b, c), PipelineStage::Composite);
}

TEST(FirstStaleStage, MapsEachPartToItsStage)
{
    const struct {
        RegionPart part;
        PipelineStage stage;
    } table[] = {
        {RegionPart::Name, PipelineStage::UpToDate},   {RegionPart::Visibility, PipelineStage::Composite},
        {RegionPart::Silhouette, PipelineStage::Grid}, {RegionPart::Splits, PipelineStage::Grid},
        {RegionPart::SplitGaps, PipelineStage::Depth}, {RegionPart::Placements, PipelineStage::Normals},
        {RegionPart::Strokes, PipelineStage::Normals}, {RegionPart::Contour, PipelineStage::Normals},
        {RegionPart::Depth, PipelineStage::Uv},        {RegionPart::TextureChoice, PipelineStage::Composite},
        {RegionPart::PinImage, PipelineStage::Uv},     {RegionPart::TextureTransform, PipelineStage::UvTransform},
        {RegionPart::UvMode, PipelineStage::Uv},       {RegionPart::Blend, PipelineStage::Composite},
    };
    unsigned covered = 0;
    for (const auto &row : table) {
        EXPECT_EQ(firstStaleStage(row.part), row.stage) << RegionParts(row.part);
        covered |= static_cast<unsigned>(row.part);
    }
    EXPECT_EQ(covered, static_cast<unsigned>(RegionPart::All)); // every part has its row
    EXPECT_EQ(firstStaleStage(RegionPart::None), PipelineStage::UpToDate);
    EXPECT_EQ(firstStaleStage(RegionPart::All), PipelineStage::Grid);
}

TEST(FirstStaleStage, SeveralPartsGiveTheEarliestStage)
{
    EXPECT_EQ(firstStaleStage(RegionPart::Blend | RegionPart::TextureTransform), PipelineStage::UvTransform);
    EXPECT_EQ(firstStaleStage(RegionPart::Name | RegionPart::Visibility), PipelineStage::Composite);
    EXPECT_EQ(firstStaleStage(RegionPart::SplitGaps | RegionPart::Depth), PipelineStage::Depth);
    EXPECT_EQ(firstStaleStage(RegionPart::Strokes | RegionPart::SplitGaps | RegionPart::PinImage),
              PipelineStage::Normals);
    EXPECT_EQ(firstStaleStage(RegionPart::Blend | RegionPart::Splits), PipelineStage::Grid);
    // Pasting a texture where there was none: the choice, the pin and the
    // transform together need the uv stage.
    EXPECT_EQ(firstStaleStage(RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform),
              PipelineStage::Uv);
}

TEST(FirstStaleStage, TheStrokeReachRedoesTheNormals)
{
    const Region a = disc(50, 50, 30);
    Region b = a;
    b.strokeReach = 2.5;
    EXPECT_EQ(firstStaleStage(a, b), PipelineStage::Normals);
}

TEST(RegionPipeline, ComputesThePlacedSphere)
{
    RegionPipeline pipeline;
    const Region region = disc(60, 60, 40);
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    ASSERT_TRUE(pipeline.grid());
    ASSERT_TRUE(pipeline.normals());
    const RegionGrid &g = *pipeline.grid();
    const NormalField &n = *pipeline.normals();
    EXPECT_EQ(n.width, g.width);
    EXPECT_EQ(n.height, g.height);
    // A placement alone keeps the placed shape: the sphere's normals.
    double sum = 0;
    long long count = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            if (!g.isInside(i, j))
                continue;
            const double x = (g.x0 + i + 0.5 - 60) / 40.0;
            const double y = -(g.y0 + j + 0.5 - 60) / 40.0;
            const double r2 = x * x + y * y;
            if (r2 > 0.8)
                continue;
            const float exact[3] = {float(x), float(y), float(std::sqrt(1 - r2))};
            sum += angleDeg(n.at(i, j), exact);
            ++count;
        }
    ASSERT_GT(count, 3000);
    EXPECT_LT(sum / count, 1.5);
}

TEST(RegionPipeline, RerunsOnlyWhatAnEditMadeStale)
{
    RegionPipeline pipeline;
    Region region = disc(60, 60, 40);
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_EQ(pipeline.stats().gridBuilds, 1);
    EXPECT_EQ(pipeline.stats().solverSetups, 1);
    EXPECT_EQ(pipeline.stats().normalSolves, 1);
    const auto normals = pipeline.normals();

    // Nothing changed, a rename, a texture transform: no solve.
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    region.name = "Ball";
    region.texture = TextureBinding{"checker", {60, 60}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    region.texture->rotation = 30;
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    region.blend.opacity = 0.3;
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_EQ(pipeline.stats().normalSolves, 1);
    EXPECT_EQ(pipeline.normals(), normals);

    // A stroke: a new solve on the same grid and solver set-up.
    region.strokes.push_back({{{30, 60}, {90, 60}}, PaletteKind::Convex, {{-0.9, 0}, {0.9, 0}}});
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_EQ(pipeline.stats().gridBuilds, 1);
    EXPECT_EQ(pipeline.stats().solverSetups, 1);
    EXPECT_EQ(pipeline.stats().normalSolves, 2);
    EXPECT_NE(pipeline.normals(), normals);

    // A silhouette edit: a new grid.
    region.silhouette[3].x += 2;
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_EQ(pipeline.stats().gridBuilds, 2);
    EXPECT_EQ(pipeline.stats().solverSetups, 2);
    EXPECT_EQ(pipeline.stats().normalSolves, 3);
}

// The preview quality: a looser tolerance stops the solve sooner (fewer
// iterations, a larger last step, still near the sphere); asking for more
// accuracy than the field has solves it again without any edit, and asking
// for less does not.
TEST(RegionPipeline, ALooserNormalToleranceStopsSoonerAndATighterOneSolvesAgain)
{
    Region region = disc(60, 60, 40);
    region.strokes.push_back({{{30, 60}, {90, 60}}, PaletteKind::Convex, {{-0.9, 0}, {0.9, 0}}});
    RegionPipeline pipeline;
    PipelineControl quick;
    quick.normalTolerance = 1e-3;
    ASSERT_TRUE(pipeline.update(region, 120, 120, quick));
    EXPECT_EQ(pipeline.stats().normalSolves, 1);
    const int quickIterations = pipeline.stats().lastIterations;
    EXPECT_LE(pipeline.stats().lastStepEnergy, 1e-3);
    EXPECT_GT(pipeline.stats().lastStepEnergy, 1e-6);
    const auto loose = pipeline.normals();

    ASSERT_TRUE(pipeline.update(region, 120, 120)); // the default, 1e-6
    EXPECT_EQ(pipeline.stats().normalSolves, 2);
    EXPECT_LE(pipeline.stats().lastStepEnergy, 1e-6);
    EXPECT_LT(quickIterations, pipeline.stats().lastIterations);
    const auto tight = pipeline.normals();
    // The quick field is close to the accurate one already.
    const NormalField &a = *loose, &b = *tight;
    ASSERT_EQ(a.n.size(), b.n.size());
    double worst = 0;
    for (std::size_t k = 0; k + 2 < a.n.size(); k += 3)
        if (b.n[k + 2] != 0.0f)
            worst = std::max(worst, angleDeg(&a.n[k], &b.n[k]));
    EXPECT_LT(worst, 5.0);
    EXPECT_GT(worst, 0.0);

    ASSERT_TRUE(pipeline.update(region, 120, 120, quick)); // looser than the field: kept
    EXPECT_EQ(pipeline.stats().normalSolves, 2);
    EXPECT_EQ(pipeline.normals(), tight);
}

// A one-off render solves in the solver's low-memory mode and frees it after
// the solve: the same normals to the tolerance, and a later edit sets the
// solver up again.
TEST(RegionPipeline, AOneOffRenderFreesTheSolverAndGivesTheSameNormals)
{
    RegionPipeline kept, oneOff;
    PipelineControl freeing;
    freeing.keepSolver = false;
    Region region = disc(60, 60, 40);
    ASSERT_TRUE(kept.update(region, 120, 120));
    ASSERT_TRUE(oneOff.update(region, 120, 120, freeing));
    auto worstAngle = [&] {
        const RegionGrid &g = *kept.grid();
        double worst = 0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.isInside(i, j))
                    worst = std::max(worst, angleDeg(kept.normals()->at(i, j), oneOff.normals()->at(i, j)));
        return worst;
    };
    EXPECT_LT(worstAngle(), 0.05);

    region.strokes.push_back({{{30, 60}, {90, 60}}, PaletteKind::Convex, {{-0.9, 0}, {0.9, 0}}});
    ASSERT_TRUE(kept.update(region, 120, 120));
    ASSERT_TRUE(oneOff.update(region, 120, 120, freeing));
    EXPECT_EQ(kept.stats().solverSetups, 1); // the stroke reused the set-up
    EXPECT_EQ(oneOff.stats().solverSetups, 2); // it had been freed
    EXPECT_LT(worstAngle(), 0.05); // both solved to 1e-6, from nearly the same warm start
}

TEST(RegionPipeline, ACancelledUpdateResumesLater)
{
    RegionPipeline pipeline;
    const Region region = disc(60, 60, 40);
    std::atomic<bool> cancel{true};
    PipelineControl control;
    control.cancel = &cancel;
    EXPECT_FALSE(pipeline.update(region, 120, 120, control));
    EXPECT_EQ(pipeline.stats().normalSolves, 0);
    cancel = false;
    EXPECT_TRUE(pipeline.update(region, 120, 120, control));
    EXPECT_EQ(pipeline.stats().normalSolves, 1);
    EXPECT_EQ(pipeline.stats().gridBuilds, 1);
}

TEST(RegionPipeline, AnEmptyRegionGivesAnEmptyField)
{
    RegionPipeline pipeline;
    Region region = disc(-500, -500, 10); // entirely outside the image
    ASSERT_TRUE(pipeline.update(region, 100, 100));
    EXPECT_EQ(pipeline.grid()->pixelCount, 0);
    EXPECT_EQ(pipeline.normals()->width * pipeline.normals()->height, 0);
}

TEST(RegionPipeline, TextureStagesGiveUvDepthAndDistortion)
{
    ImageBuffer base(120, 120, 3, PixelType::UInt8);
    auto mip = std::make_shared<const MipTexture>(generateChecker(64, 64));
    PipelineInputs inputs;
    inputs.base = &base;
    inputs.texture = [&](const std::string &) { return mip; };
    RegionPipeline pipeline;
    Region region = disc(60, 60, 40);
    region.texture = TextureBinding{"checker", {60, 60}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    ASSERT_TRUE(pipeline.update(region, inputs));
    ASSERT_TRUE(pipeline.depth());
    ASSERT_TRUE(pipeline.uvMap());
    ASSERT_TRUE(pipeline.distortion());
    EXPECT_EQ(pipeline.stats().uvSolves, 1);
    // The pin point (60, 60) is the corner of four pixels: it shows texture
    // point (0, 0), the mean of their centres' points (the map is smooth at
    // the sphere's front), and the pixel below right of it is about half a
    // texel (scale 1) further along s and t. A pixel to the right is about
    // one texel further along s.
    const RegionUvMap &uv = *pipeline.uvMap();
    const size_t pin = uv.index(60 - uv.x0, 60 - uv.y0);
    const size_t W = static_cast<size_t>(uv.width);
    for (int c = 0; c < 2; ++c) {
        const double mean = 0.25
            * (uv.st[2 * pin + c] + uv.st[2 * (pin - 1) + c] + uv.st[2 * (pin - W) + c] + uv.st[2 * (pin - W - 1) + c]);
        EXPECT_NEAR(mean, 0.0, 1e-3);
        EXPECT_NEAR(uv.st[2 * pin + c], 0.5, 0.02);
    }
    EXPECT_TRUE(pipeline.surfaceCoords());
    EXPECT_FALSE(pipeline.surfaceCoords()->pinMoved);
    EXPECT_NEAR(uv.st[2 * (pin + 1)] - uv.st[2 * pin], 1.0, 0.1);
    EXPECT_NEAR(uv.st[2 * (pin + 1) + 1] - uv.st[2 * pin + 1], 0.0, 0.1);
    const DistortionMap &dist = *pipeline.distortion();
    EXPECT_GT(dist.summary.pixels, 3000);
    // A sphere's surface is not flat, yet near the pin the texture lies on it
    // with little stretch: the mean errors stay small.
    EXPECT_LT(dist.summary.meanRotationError, 0.15);
    EXPECT_LT(dist.summary.meanScaleError, 0.15);
    EXPECT_FALSE(pipeline.bounds().isEmpty());

    // The map is the pipeline's cached stage, not a copy per call: the
    // reference above stays valid until the next update().
    const auto held = pipeline.uvMap();
    EXPECT_EQ(held.get(), &uv);
    EXPECT_EQ(pipeline.uvMap(), held);
    const size_t uvValues = uv.st.size();

    // Rotating the texture reruns no propagation and keeps the distortion.
    const auto distortion = pipeline.distortion();
    region.texture->rotation = 45;
    ASSERT_TRUE(pipeline.update(region, inputs));
    EXPECT_EQ(pipeline.stats().uvSolves, 1);
    EXPECT_EQ(pipeline.distortion(), distortion);
    // The new transform shows in the map: [s, t] = Rot(45) [a, b] about the
    // pin point (uv/TextureTransform.h). `held` keeps the unrotated map: the
    // pin pixel's (0.5, 0.5) turns to (0, sqrt(1/2)), and the pixel right of
    // it, about (1.5, 0.5), to about (sqrt(1/2), sqrt(2)).
    const RegionUvMap &turned = *pipeline.uvMap();
    ASSERT_EQ(turned.st.size(), uvValues);
    const double c45 = std::sqrt(0.5);
    for (size_t k : {pin, pin + 1, pin + W, pin - W - 1}) {
        const double a = uv.st[2 * k], b = uv.st[2 * k + 1];
        EXPECT_NEAR(turned.st[2 * k], c45 * (a - b), 1e-4);
        EXPECT_NEAR(turned.st[2 * k + 1], c45 * (a + b), 1e-4);
    }
    EXPECT_NEAR(turned.st[2 * pin], 0.0, 0.03);
    EXPECT_NEAR(turned.st[2 * pin + 1], c45, 0.03);
    EXPECT_NEAR(turned.st[2 * (pin + 1)], c45, 0.1);
    EXPECT_NEAR(turned.st[2 * (pin + 1) + 1], std::sqrt(2.0), 0.1);
    EXPECT_NE(pipeline.uvMap(), held);
    EXPECT_EQ(pipeline.uvMap().get(), &turned);
    // Moving the pin propagates again.
    region.texture->pinImage = {55, 62};
    ASSERT_TRUE(pipeline.update(region, inputs));
    EXPECT_EQ(pipeline.stats().uvSolves, 2);
}

// A silhouette edit that leaves the pin outside: the pipeline holds the pin
// at the nearest inside pixel centre and says so; the region keeps its pin,
// so moving the silhouette back puts the texture where it was.
TEST(RegionPipeline, APinLeftOutsideBySilhouetteEditIsHeldAtTheNearestInsidePoint)
{
    ImageBuffer base(120, 120, 3, PixelType::UInt8);
    auto mip = std::make_shared<const MipTexture>(generateChecker(64, 64));
    PipelineInputs inputs;
    inputs.base = &base;
    inputs.texture = [&](const std::string &) { return mip; };
    RegionPipeline pipeline;
    Region region = disc(60, 60, 30);
    region.texture = TextureBinding{"checker", {80.25, 60.5}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    ASSERT_TRUE(pipeline.update(region, inputs));
    EXPECT_FALSE(pipeline.surfaceCoords()->pinMoved);
    const std::vector<float> before = pipeline.uvMap()->st;

    Region moved = disc(40, 60, 12); // the pin (80.25, 60.5) is now right of it
    moved.texture = region.texture;
    ASSERT_TRUE(pipeline.update(moved, inputs));
    const SurfaceCoords &c = *pipeline.surfaceCoords();
    EXPECT_TRUE(c.pinMoved);
    EXPECT_EQ(c.pixelsReached, pipeline.grid()->pixelCount);
    const RegionGrid &g = *pipeline.grid();
    EXPECT_TRUE(g.isInside(static_cast<int>(c.pinPoint.x) - g.x0, static_cast<int>(c.pinPoint.y) - g.y0));
    EXPECT_NEAR(c.pinPoint.y, 60.5, 1.0);
    EXPECT_GT(c.pinPoint.x, 50.0);
    EXPECT_FALSE(pipeline.bounds().isEmpty());

    ASSERT_TRUE(pipeline.update(region, inputs));
    EXPECT_FALSE(pipeline.surfaceCoords()->pinMoved);
    // The same up to the normal solve's tolerance (it starts from the last field).
    const auto afterMap = pipeline.uvMap();
    const std::vector<float> &after = afterMap->st;
    ASSERT_EQ(after.size(), before.size());
    double worst = 0;
    for (size_t k = 0; k < after.size(); ++k) {
        ASSERT_EQ(std::isnan(after[k]), std::isnan(before[k]));
        if (!std::isnan(after[k]))
            worst = std::max(worst, std::abs(static_cast<double>(after[k]) - before[k]));
    }
    EXPECT_LT(worst, 0.05);
}

// A placement alone needs no normal solve: the pipeline shows it at once and
// leaves the solver's set-up for prepareSolver() (the editor's idle time).
// The first stroke then solves from the prepared set-up, with the same
// normals as a pipeline that never deferred anything.
TEST(RegionPipeline, APlacementAloneLeavesTheSolverSetUpForIdleTime)
{
    Region region = disc(60, 60, 40);
    RegionPipeline pipeline;
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_TRUE(pipeline.solverNeedsPreparing());
    EXPECT_EQ(pipeline.stats().lastIterations, 0);
    const std::size_t deferred = pipeline.memoryBytes();
    std::atomic<bool> cancel{true};
    EXPECT_FALSE(pipeline.prepareSolver(&cancel));
    EXPECT_TRUE(pipeline.solverNeedsPreparing());
    EXPECT_TRUE(pipeline.prepareSolver());
    EXPECT_FALSE(pipeline.solverNeedsPreparing());
    EXPECT_GT(pipeline.memoryBytes(), deferred); // the hierarchy exists now

    region.strokes.push_back({{{30, 60}, {90, 60}}, PaletteKind::Convex, {{-0.9, 0}, {0.9, 0}}});
    ASSERT_TRUE(pipeline.update(region, 120, 120));
    EXPECT_EQ(pipeline.stats().solverSetups, 1);
    EXPECT_GT(pipeline.stats().lastIterations, 0);
    RegionPipeline direct;
    ASSERT_TRUE(direct.update(region, 120, 120));
    const RegionGrid &g = *pipeline.grid();
    double worst = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j))
                worst = std::max(worst, angleDeg(pipeline.normals()->at(i, j), direct.normals()->at(i, j)));
    EXPECT_LT(worst, 0.05);
}
