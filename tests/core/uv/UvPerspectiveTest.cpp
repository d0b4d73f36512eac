// Perspective (paper Eq. 3-4 about the image centre) and bridges across
// gapped splits (section 4.3, Fig. 9), on planes whose answer is known.

#include "uv/UvDistortion.h"

#include "UvTestPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace ts {
namespace {

using test::UvPipeline;

constexpr double kTilt = std::numbers::pi / 4;

// A 60 x 60 plane tilted back by 45 degrees at (20, 30) in a 100 x 120 image
// (principal point (50, 60), the region's centre), `depth` 1 -> 2.
UvPipeline tiltedPlane(DepthRange range = {1.0, 2.0}, std::optional<Vec2> principal = Vec2{50, 60})
{
    const RegionGrid g = test::makeGrid(
        60, 60, [](int, int) { return true; }, {}, 20, 30);
    return test::runUv(g, test::tiltedBackField(g, kTilt), {}, range, principal);
}

double texelsPerPixel(const RegionGrid &g, const UvMap &uv, int i0, int j0, int i1, int j1)
{
    const size_t k0 = static_cast<size_t>(g.index(i0, j0)), k1 = static_cast<size_t>(g.index(i1, j1));
    return std::hypot(uv.st[2 * k1] - uv.st[2 * k0], uv.st[2 * k1 + 1] - uv.st[2 * k0 + 1]);
}

// The far (top) edge shows twice the texels per pixel of the near (bottom)
// edge, along the rows and along the columns, in both modes: the offsets are
// differences of one embedding, so least squares honours them too.
TEST(UvPerspective, TiltedPlaneDoublesTexelsAtTheFarEdgeAlongRowsAndColumns)
{
    const UvPipeline p = tiltedPlane();
    const RegionGrid &g = p.grid;
    const int w = g.width, h = g.height;
    EXPECT_DOUBLE_EQ(p.depth.extremes.furthestPoint.y, g.y0 + 0.5);
    EXPECT_DOUBLE_EQ(p.depth.extremes.nearestPoint.y, g.y0 + h - 0.5);
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        // The pin off the principal point's column and row.
        const SurfaceCoords c = test::solveUv(p, mode, test::pixelCentre(g, 12, 40));
        ASSERT_EQ(c.pixelsReached, g.pixelCount);
        TextureBinding b;
        b.scale = 3.0;
        const UvMap uv = applyTextureTransform(c, b);
        for (int i : {w / 2, 8, w - 9}) {
            const double farH = texelsPerPixel(g, uv, i, 0, i + 1, 0),
                         nearH = texelsPerPixel(g, uv, i, h - 1, i + 1, h - 1);
            const double farV = texelsPerPixel(g, uv, i, 0, i, 1), nearV = texelsPerPixel(g, uv, i, h - 2, i, h - 1);
            SCOPED_TRACE(testing::Message() << "mode " << static_cast<int>(mode) << " column " << i);
            EXPECT_NEAR(farH / nearH, 2.0, 0.2);
            EXPECT_NEAR(nearH, 3.0, 0.1); // scale * ratio
            if (i == w / 2)
                RecordProperty(std::string(mode == UvMode::Global ? "global" : "propagate") + "_ratios",
                               std::to_string(farH / nearH) + "," + std::to_string(farV / nearV));
            if (i == w / 2) {
                // On the principal point's column the vertical step has no lateral part.
                EXPECT_NEAR(farV / nearV, 2.0, 0.2);
                EXPECT_NEAR(nearV, 3.0 * std::sqrt(2.0), 0.15); // scale * ratio * sqrt 2 (45 degrees)
            } else {
                // Away from it, the lateral part (r_b - r_a)(x - c_x) adds to the step.
                const double x = g.x0 + i + 0.5 - 50.0, dr = 1.0 / (h - 1);
                EXPECT_NEAR(nearV, 3.0 * std::hypot(std::sqrt(2.0), dr * x), 0.15);
                EXPECT_NEAR(farV, 3.0 * std::hypot(2.0 * std::sqrt(2.0), dr * x), 0.3);
            }
        }
        // Consistent offsets: both modes give the same map, and it is the
        // analytic one, U = r(y) (x - c_x) + const.
        const DistortionMap dm = measureUvDistortion(p.links, c, 1.0);
        EXPECT_LT(dm.summary.maxRotationError, 0.02);
        if (mode == UvMode::Global) {
            const SurfaceCoords q = propagateUv(p.links, test::pixelCentre(g, 12, 40));
            double worst = 0;
            for (size_t k = 0; k < q.coords.size(); ++k)
                worst = std::max(worst, std::abs(static_cast<double>(q.coords[k]) - c.coords[k]));
            EXPECT_LT(worst, 0.05);
        }
    }
}

// Texture lines x = const on the surface (U = k) meet at one vanishing point
// on the principal point's column, and stay straight. r is linear in the
// estimated depth (the spec), which is linear in y on a plane, so an iso-line
// is x - c_x = K / r(y): its bow from a straight line is at most
// K (1/2 (1 + 1/R) - 1/r_mid) with R = furthest / nearest, 8.3 % of K at
// R = 2 and 1.1 % at R = 1.25 (docs/algorithms/depth-uv.md).
TEST(UvPerspective, TextureLinesConvergeToAVanishingPointOnTheCentreColumn)
{
    for (double R : {2.0, 1.25}) {
        const UvPipeline p = tiltedPlane({1.0, R});
        const RegionGrid &g = p.grid;
        for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
            SCOPED_TRACE(testing::Message() << "R " << R << " mode " << static_cast<int>(mode));
            const SurfaceCoords c = test::solveUv(p, mode, test::pixelCentre(g, 12, 40));
            // U on the centre column's line (c_x = 50), per row: the line U = U_c(j) is x = 50.
            struct Line {
                double a, b, worst;
            };
            auto isoLine = [&](double offsetAtBottom) {
                // The iso-U line through (50 + offset, bottom row centre).
                const int jb = g.height - 1;
                auto uAt = [&](double x, int j) {
                    const double fx = x - g.x0 - 0.5;
                    const int i = static_cast<int>(std::floor(fx));
                    const double t = fx - i;
                    return (1 - t) * c.at(i, j)[0] + t * c.at(i + 1, j)[0];
                };
                const double target = uAt(50.0 + offsetAtBottom, jb);
                std::vector<double> ys, xs;
                for (int j = 0; j < g.height; ++j) {
                    // Solve U(x, j) = target along the row (U is monotone in x).
                    for (int i = 0; i + 1 < g.width; ++i) {
                        const double u0 = c.at(i, j)[0], u1 = c.at(i + 1, j)[0];
                        if ((u0 - target) * (u1 - target) <= 0 && u1 != u0) {
                            xs.push_back(g.x0 + i + 0.5 + (target - u0) / (u1 - u0));
                            ys.push_back(g.y0 + j + 0.5);
                            break;
                        }
                    }
                }
                EXPECT_EQ(static_cast<int>(xs.size()), g.height);
                // Least-squares line x = a + b y.
                double sy = 0, sx = 0, syy = 0, sxy = 0;
                const double m = static_cast<double>(xs.size());
                for (size_t q = 0; q < xs.size(); ++q) {
                    sy += ys[q];
                    sx += xs[q];
                    syy += ys[q] * ys[q];
                    sxy += xs[q] * ys[q];
                }
                Line l;
                l.b = (m * sxy - sx * sy) / (m * syy - sy * sy);
                l.a = (sx - l.b * sy) / m;
                l.worst = 0;
                for (size_t q = 0; q < xs.size(); ++q)
                    l.worst = std::max(l.worst, std::abs(xs[q] - (l.a + l.b * ys[q])));
                return l;
            };
            const double bow = 0.5 * (1 + 1 / R) - 1 / (0.5 * (1 + R));
            std::vector<Line> lines;
            for (double k : {-24.0, -12.0, 12.0, 24.0}) {
                const Line l = isoLine(k);
                EXPECT_LE(l.worst, std::abs(k) * bow + 0.05) << "offset " << k;
                EXPECT_GT(l.b * k, 0.0) << "converges upwards, offset " << k;
                lines.push_back(l);
            }
            // Every pair meets at the same point, on the column x = 50.
            std::vector<Vec2> meets;
            for (size_t a = 0; a < lines.size(); ++a)
                for (size_t b2 = a + 1; b2 < lines.size(); ++b2) {
                    const double y = (lines[b2].a - lines[a].a) / (lines[a].b - lines[b2].b);
                    meets.push_back({lines[a].a + lines[a].b * y, y});
                }
            for (const Vec2 &v : meets) {
                EXPECT_NEAR(v.x, 50.0, 0.5);
                EXPECT_NEAR(v.y, meets[0].y, 0.01 * std::abs(meets[0].y - 90.0) + 0.5);
            }
            // The vanishing point is above the far edge, where 1/r would reach 0
            // if the plane went on: about (R / (R - 1)) heights above the near edge.
            const double height = g.height, nearY = g.y0 + g.height;
            EXPECT_LT(meets[0].y, g.y0);
            EXPECT_NEAR((nearY - meets[0].y) / height, R / (R - 1), 0.35 * R / (R - 1));
            RecordProperty("vanishing_y_R" + std::to_string(static_cast<int>(R * 100)), std::to_string(meets[0].y));
        }
    }
}

// Without `depth` the ratio is 1 everywhere: the links are bit for bit the
// ones of the local form, whatever the principal point, and texture lines
// stay parallel.
TEST(UvPerspective, NullDepthIsOrthographicBitForBit)
{
    const UvPipeline with = tiltedPlane({1.0, 1.0}, Vec2{50, 60});
    const RegionGrid g = with.grid;
    const UvPipeline none = test::runUv(g, test::tiltedBackField(g, kTilt), {}, std::nullopt, Vec2{-300, 900});
    const UvPipeline local = test::runUv(g, test::tiltedBackField(g, kTilt), {}, std::nullopt, std::nullopt);
    for (const UvPipeline *p : {&none, &with}) {
        ASSERT_EQ(p->links.rightFwd.size(), local.links.rightFwd.size());
        EXPECT_EQ(std::memcmp(p->links.rightFwd.data(), local.links.rightFwd.data(), 4 * local.links.rightFwd.size()),
                  0);
        EXPECT_EQ(std::memcmp(p->links.rightBwd.data(), local.links.rightBwd.data(), 4 * local.links.rightBwd.size()),
                  0);
        EXPECT_EQ(std::memcmp(p->links.downFwd.data(), local.links.downFwd.data(), 4 * local.links.downFwd.size()), 0);
        EXPECT_EQ(std::memcmp(p->links.downBwd.data(), local.links.downBwd.data(), 4 * local.links.downBwd.size()), 0);
    }
    const SurfaceCoords c = propagateUv(none.links, test::pixelCentre(g, 12, 40));
    for (int j = 0; j < g.height; ++j)
        EXPECT_NEAR(c.at(50, j)[0] - c.at(10, j)[0], 40.0, 1e-3);
}

// A vertical split on a plane tilted back, the right side `gap` further: the
// step across keeps the link's image direction (right), lifted into the
// tangent plane, with length r * gap. The texture jumps across the split, not
// along the slope.
TEST(UvBridges, VerticalSplitOnATiltedPlaneJumpsAcrossIt)
{
    for (double gap : {5.0, 20.0}) {
        Region r;
        r.silhouette = {{10, 5}, {50, 5}, {50, 35}, {10, 35}};
        Split s;
        s.points = {{30.05, 0.0}, {30.05, 40.0}};
        s.gap = gap;
        s.far = Vec2{45, 15};
        r.splits = {s};
        const RegionGrid g = buildRegionGrid(r, 100, 100);
        ASSERT_EQ(g.subregionCount, 2);
        for (std::optional<DepthRange> range :
             {std::optional<DepthRange>{}, std::optional<DepthRange>{DepthRange{1.0, 1.5}}}) {
            const UvPipeline p = test::runUv(g, test::tiltedBackField(g, kTilt), r.splits, range, Vec2{50, 50});
            EXPECT_EQ(p.links.bridgeCount, g.height);
            for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
                SCOPED_TRACE(testing::Message() << "gap " << gap << " perspective " << range.has_value() << " mode "
                                                << static_cast<int>(mode));
                const SurfaceCoords c = test::solveUv(p, mode, {15.5, 20.5});
                for (int j = 1; j + 1 < g.height; ++j) {
                    const size_t a = static_cast<size_t>(g.index(19, j));
                    const double ratio = 0.5 * (p.ratio[a] + p.ratio[a + 1]);
                    const double across = c.at(20, j)[0] - c.at(19, j)[0];
                    const double along = c.at(20, j)[1] - c.at(19, j)[1];
                    EXPECT_NEAR(across, ratio * gap, 0.05 * ratio * gap);
                    EXPECT_NEAR(along, 0.0, 0.05 * gap);
                }
            }
        }
    }
}

// A diagonal split on the same plane. Each bridge keeps its own link's image
// direction (a right link jumps right, a vertical link up or down on the
// surface), with length r * smallest difference; least squares then shifts
// the far side by the mean of the bridges' excess over the continuous step.
TEST(UvBridges, DiagonalSplitOnATiltedPlaneKeepsEachLinksDirection)
{
    const double gap = 12.0;
    Region r;
    r.silhouette = {{5, 5}, {55, 5}, {55, 55}, {5, 55}};
    Split s;
    s.points = {{0.0, 0.3}, {60.0, 60.3}}; // y = x + 0.3: cuts right and down links
    s.gap = gap;
    s.far = Vec2{45, 15}; // the upper-right side is further
    r.splits = {s};
    const RegionGrid g = buildRegionGrid(r, 100, 100);
    ASSERT_EQ(g.subregionCount, 2);
    const NormalField f = test::tiltedBackField(g, kTilt);
    const UvPipeline p = test::runUv(g, f, r.splits);
    const UvPipeline whole = test::runUv(g, f); // the continuous offsets
    ASSERT_GT(p.links.bridgeCount, 10);
    const size_t W = static_cast<size_t>(g.width);
    double excess[2] = {0, 0};
    int count = 0;
    for (size_t k = 0; k < p.links.pixels(); ++k) {
        for (int axis = 0; axis < 2; ++axis) {
            const std::uint8_t kind = axis == 0 ? p.links.right[k] : p.links.down[k];
            if (kind != UvBridge)
                continue;
            const float *o = (axis == 0 ? p.links.rightFwd : p.links.downFwd).data() + 2 * k;
            const float *o0 = (axis == 0 ? whole.links.rightFwd : whole.links.downFwd).data() + 2 * k;
            const size_t b = k + (axis == 0 ? 1 : W);
            const double len = std::abs(static_cast<double>(p.depth.depth[b]) - p.depth.depth[k]);
            // The direction of the continuous step (the link lifted), the length of the bridge.
            const double l0 = std::hypot(o0[0], o0[1]), l = std::hypot(o[0], o[1]);
            EXPECT_NEAR(o[0] * o0[1] - o[1] * o0[0], 0.0, 1e-4 * l * l0);
            EXPECT_GT(o[0] * o0[0] + o[1] * o0[1], 0.0);
            EXPECT_LE(l, len + 1e-3);
            EXPECT_GE(l, len - 0.5 - 1e-3);
            // Near -> far: the lower-left pixel (a = k for a right link, b for a down link) is near.
            const double sign = axis == 0 ? 1.0 : -1.0;
            excess[0] += sign * (o[0] - o0[0]);
            excess[1] += sign * (o[1] - o0[1]);
            ++count;
        }
    }
    excess[0] /= count;
    excess[1] /= count;
    const SurfaceCoords c = solveUvGlobal(p.links, {10.5, 50.5});
    const SurfaceCoords c0 = solveUvGlobal(whole.links, {10.5, 50.5});
    // The far side is the continuous map shifted by the mean excess.
    for (int j = 5; j < 30; j += 3)
        for (int i = j + 10; i < std::min(g.width, j + 30); i += 3) {
            EXPECT_NEAR(c.at(i, j)[0] - c0.at(i, j)[0], excess[0], 0.05 * gap);
            EXPECT_NEAR(c.at(i, j)[1] - c0.at(i, j)[1], excess[1], 0.05 * gap);
        }
    // Analytically: a right bridge's excess is (m - 1, 0), a vertical one's
    // (0, -(m - sqrt 2)) near -> far (a vertical pixel step is sqrt 2 units of
    // the 45-degree plane), m the smallest depth difference; the shift points
    // away from the near side, in the image directions of the bridges (on
    // this plane the vertical cut links differ by the slope, so only the
    // right links are bridges).
    double m = 1e30;
    for (const SplitLink &l : p.splitLinks.links)
        m = std::min(m,
                     std::abs(static_cast<double>(p.depth.depth[static_cast<size_t>(l.b)])
                              - p.depth.depth[static_cast<size_t>(l.a)]));
    int rights = 0, downs = 0;
    for (size_t k = 0; k < p.links.pixels(); ++k) {
        rights += p.links.right[k] == UvBridge;
        downs += p.links.down[k] == UvBridge;
    }
    EXPECT_NEAR(excess[0], rights * (m - 1.0) / count, 1e-3);
    EXPECT_NEAR(excess[1], -downs * (m - std::sqrt(2.0)) / count, 1e-3);
    EXPECT_GT(excess[0], 0.5 * gap);
    RecordProperty("diagonal_shift", std::to_string(excess[0]) + "," + std::to_string(excess[1]));
}

} // namespace
} // namespace ts
