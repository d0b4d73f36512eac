#include "uv/UvLinks.h"

#include "depth/DepthIntegration.h"
#include "depth/detail/ParallelRows.h"
#include "uv/SurfaceCoords.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace ts {

void tangentPlaneOffset(const float *n, double ox, double oy, double oz, double length, float *out)
{
    double nx = n[0], ny = n[1], nz = std::max(0.0, static_cast<double>(n[2]));
    double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(nn > 0.0) || !std::isfinite(nn)) {
        nx = ny = 0.0;
        nz = nn = 1.0;
    }
    nx /= nn;
    ny /= nn;
    nz /= nn;
    const double olen = std::sqrt(ox * ox + oy * oy + oz * oz);
    const double L = length < 0.0 ? olen : length;
    // 1. into the tangent plane.
    double dt = ox * nx + oy * ny + oz * nz;
    double tx = ox - dt * nx, ty = oy - dt * ny, tz = oz - dt * nz;
    double tl = std::sqrt(tx * tx + ty * ty + tz * tz);
    if (!(tl > 1e-9 * std::max(olen, 1e-30))) {
        // O along the normal: fall back on the image-plane step.
        dt = ox * nx + oy * ny;
        tx = ox - dt * nx;
        ty = oy - dt * ny;
        tz = -dt * nz;
        tl = std::sqrt(tx * tx + ty * ty + tz * tz);
        if (!(tl > 0.0)) {
            out[0] = out[1] = 0.0f;
            return;
        }
    }
    const double s = L / tl;
    tx *= s;
    ty *= s;
    tz *= s;
    // 2. smallest rotation taking n to z: R v = v + k x v + (k (k.v) - v |k|^2) / (1 + nz), k = n x z.
    const double kx = ny, ky = -nx;
    const double cx = ky * tz, cy = -kx * tz; // k x t (its z part is not needed)
    const double kd = kx * tx + ky * ty, k2 = kx * kx + ky * ky;
    const double inv = 1.0 / (1.0 + nz);
    const double rx = tx + cx + (kx * kd - tx * k2) * inv;
    const double ry = ty + cy + (ky * kd - ty * k2) * inv;
    // 3. image axes.
    out[0] = static_cast<float>(rx);
    out[1] = static_cast<float>(-ry);
}

int pinPixelIndex(int x0, int y0, int width, int height, const std::vector<std::uint8_t> &inside, Vec2 p)
{
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return -1;
    const double fi = std::floor(p.x - x0), fj = std::floor(p.y - y0);
    if (fi < 0 || fj < 0 || fi >= width || fj >= height)
        return -1;
    const size_t k = static_cast<size_t>(fj) * static_cast<size_t>(width) + static_cast<size_t>(fi);
    return k < inside.size() && inside[k] ? static_cast<int>(k) : -1;
}

PinPlacement placePin(int x0, int y0, int width, int height, const std::vector<std::uint8_t> &inside, Vec2 p)
{
    PinPlacement out;
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return out;
    out.index = pinPixelIndex(x0, y0, width, height, inside, p);
    if (out.index >= 0) {
        out.point = p;
        return out;
    }
    double best = std::numeric_limits<double>::infinity();
    const size_t W = static_cast<size_t>(std::max(width, 0));
    for (size_t k = 0; k < inside.size() && W > 0; ++k) {
        if (!inside[k])
            continue;
        const double cx = x0 + static_cast<double>(k % W) + 0.5, cy = y0 + static_cast<double>(k / W) + 0.5;
        const double d = (cx - p.x) * (cx - p.x) + (cy - p.y) * (cy - p.y);
        if (d < best) {
            best = d;
            out.index = static_cast<int>(k);
            out.point = {cx, cy};
        }
    }
    out.moved = out.index >= 0;
    return out;
}

UvLinks buildUvLinks(const RegionGrid &grid, const NormalField &normals, const DepthMap &depth,
                     const std::vector<float> &ratio, const SplitLinks &links, const std::vector<Split> &splits,
                     const UvLinkOptions &options)
{
    const auto t0 = std::chrono::steady_clock::now();
    UvLinks L;
    L.x0 = grid.x0;
    L.y0 = grid.y0;
    L.width = grid.width;
    L.height = grid.height;
    const int w = grid.width, h = grid.height;
    const size_t n = L.pixels();
    L.inside = grid.inside;
    const bool consistent = n > 0 && grid.inside.size() == n && depth.depth.size() == n && grid.label.size() == n
        && grid.linkRight.size() == n && grid.linkDown.size() == n;
    if (!consistent) {
        L.right.assign(n, UvNoLink);
        L.down.assign(n, UvNoLink);
        L.rightFwd.assign(2 * n, 0.0f);
        L.rightBwd.assign(2 * n, 0.0f);
        L.downFwd.assign(2 * n, 0.0f);
        L.downBwd.assign(2 * n, 0.0f);
        return L;
    }
    // Every entry is written by the pass over the pixels below.
    L.right.resize(n);
    L.down.resize(n);
    L.rightFwd.resize(2 * n);
    L.rightBwd.resize(2 * n);
    L.downFwd.resize(2 * n);
    L.downBwd.resize(2 * n);
    static const float facing[3] = {0.0f, 0.0f, 1.0f};
    const bool haveNormals = normals.width == w && normals.height == h && normals.n.size() >= 3 * n;
    auto nrm = [&](size_t k) { return haveNormals ? normals.n.data() + 3 * k : facing; };
    auto rat = [&](size_t k) { return ratio.size() == n ? static_cast<double>(ratio[k]) : 1.0; };

    // Eq. 3 about the principal point c: the lateral term (r_b - r_a) (m - c)
    // of the link's midpoint m, its component across the depth gradient only.
    const bool perspective = options.principalPoint.has_value() && ratio.size() == n;
    const double cx = perspective ? options.principalPoint->x : 0.0;
    const double cy = perspective ? options.principalPoint->y : 0.0;
    // The clamped depth slopes, once per pixel (only when something needs them).
    const size_t W = static_cast<size_t>(w);
    detail::LargeVector<float> slopes;
    auto computeSlopes = [&] {
        if (!slopes.empty())
            return;
        slopes.resize(2 * n);
        detail::parallelRows(h, static_cast<long long>(n), [&](int j0, int j1) {
            for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k) {
                if (!grid.inside[k]) {
                    slopes[2 * k] = slopes[2 * k + 1] = 0.0f;
                    continue;
                }
                const float *v = nrm(k);
                depthSlope(v[0], v[1], v[2], options.maxSlope, slopes[2 * k], slopes[2 * k + 1]);
            }
        });
    };
    if (perspective)
        computeSlopes();
    if (!links.links.empty())
        computeSlopes(); // bridges
    auto slopeOf = [&](size_t k, double &gx, double &gy) {
        gx = slopes[2 * k];
        gy = slopes[2 * k + 1];
    };

    // One link a -> b (b = a + 1 or a + w): both directions; length < 0 keeps |O|.
    auto setLinkAt = [&](size_t a, size_t b, int ia, int ja, bool isRight, UvLinkKind kind, double length) {
        const double r = 0.5 * (rat(a) + rat(b));
        const double dx = isRight ? 1.0 : 0.0, dy = isRight ? 0.0 : 1.0;
        float *fwd = (isRight ? L.rightFwd : L.downFwd).data() + 2 * a;
        float *bwd = (isRight ? L.rightBwd : L.downBwd).data() + 2 * a;
        (isRight ? L.right : L.down)[a] = kind;
        if (kind == UvBridge) {
            // The image direction of the link, lifted into each side's tangent
            // plane (the tangent vector whose image projection is along it).
            auto bridge = [&](size_t k, double sx, double sy, float *out) {
                double gx, gy;
                slopeOf(k, gx, gy);
                tangentPlaneOffset(nrm(k), sx, -sy, -(gx * sx + gy * sy), r * length, out);
            };
            bridge(a, dx, dy, fwd);
            bridge(b, -dx, -dy, bwd);
            return;
        }
        const double dd = static_cast<double>(depth.depth[b]) - depth.depth[a];
        double ox = r * dx, oy = -r * dy, oz = -r * dd;
        if (perspective) {
            const double dr = rat(b) - rat(a);
            if (dr != 0.0) {
                const double vx = L.x0 + ia + 0.5 + 0.5 * dx - cx, vy = L.y0 + ja + 0.5 + 0.5 * dy - cy;
                double gax, gay, gbx, gby;
                slopeOf(a, gax, gay);
                slopeOf(b, gbx, gby);
                const double gx = gax + gbx, gy = gay + gby, g2 = gx * gx + gy * gy;
                if (g2 > 1e-18) {
                    const double along = (vx * gx + vy * gy) / g2;
                    ox += dr * (vx - along * gx);
                    oy -= dr * (vy - along * gy);
                }
            }
        }
        tangentPlaneOffset(nrm(a), ox, oy, oz, -1.0, fwd);
        tangentPlaneOffset(nrm(b), -ox, -oy, -oz, -1.0, bwd);
    };
    auto setLink = [&](size_t a, size_t b, bool isRight, UvLinkKind kind, double length) {
        setLinkAt(a, b, static_cast<int>(a % static_cast<size_t>(w)), static_cast<int>(a / static_cast<size_t>(w)),
                  isRight, kind, length);
    };

    // The links that survive the splits, each pixel's two written at its own
    // index (so rows run in parallel); no link: kind 0 and zero offsets.
    detail::parallelRows(h, static_cast<long long>(n), [&](int j0, int j1) {
        for (int j = j0; j < j1; ++j) {
            for (int i = 0; i < w; ++i) {
                const size_t k = static_cast<size_t>(j) * W + static_cast<size_t>(i);
                if (i + 1 < w && grid.linkRight[k]) {
                    setLinkAt(k, k + 1, i, j, true, UvLink, -1.0);
                } else {
                    L.right[k] = UvNoLink;
                    L.rightFwd[2 * k] = L.rightFwd[2 * k + 1] = L.rightBwd[2 * k] = L.rightBwd[2 * k + 1] = 0.0f;
                }
                if (j + 1 < h && grid.linkDown[k]) {
                    setLinkAt(k, k + W, i, j, false, UvLink, -1.0);
                } else {
                    L.down[k] = UvNoLink;
                    L.downFwd[2 * k] = L.downFwd[2 * k + 1] = L.downBwd[2 * k] = L.downBwd[2 * k + 1] = 0.0f;
                }
            }
        }
    });

    // Cut links.
    std::vector<int> farLabel(splits.size(), -1);
    for (size_t s = 0; s < splits.size(); ++s)
        if (splits[s].gap > 0.0 && std::isfinite(splits[s].gap) && splits[s].far)
            farLabel[s] = subregionAt(grid, *splits[s].far);
    // Groups of bridge candidates: (split, lo label, hi label) -> link indices.
    std::map<std::tuple<int, int, int>, std::vector<size_t>> groups;
    for (size_t li = 0; li < links.links.size(); ++li) {
        const SplitLink &l = links.links[li];
        const size_t a = static_cast<size_t>(l.a), b = static_cast<size_t>(l.b);
        if (a >= n || b >= n)
            continue;
        const bool isRight = b == a + 1;
        const int la = grid.label[a], lb = grid.label[b];
        const bool gapped = l.split >= 0 && static_cast<size_t>(l.split) < splits.size()
            && splits[static_cast<size_t>(l.split)].gap > 0.0;
        if (!gapped) {
            setLink(a, b, isRight, UvLink, -1.0);
            continue;
        }
        if (la == lb)
            continue; // a gapped crease within one subregion: go around
        const int fl = farLabel[static_cast<size_t>(l.split)];
        if (fl < 0 || (fl != la && fl != lb)) {
            setLink(a, b, isRight, UvLink, -1.0); // no usable `far`: continuous, as depth does
            continue;
        }
        groups[{l.split, std::min(la, lb), std::max(la, lb)}].push_back(li);
    }
    for (const auto &[key, members] : groups) {
        double minDiff = std::numeric_limits<double>::infinity();
        for (size_t li : members) {
            const SplitLink &l = links.links[li];
            minDiff = std::min(minDiff,
                               std::abs(static_cast<double>(depth.depth[static_cast<size_t>(l.b)])
                                        - depth.depth[static_cast<size_t>(l.a)]));
        }
        for (size_t li : members) {
            const SplitLink &l = links.links[li];
            const size_t a = static_cast<size_t>(l.a), b = static_cast<size_t>(l.b);
            const double diff = std::abs(static_cast<double>(depth.depth[b]) - depth.depth[a]);
            if (diff <= minDiff + options.bridgeTolerance) {
                setLink(a, b, b == a + 1, UvBridge, minDiff);
                ++L.bridgeCount;
            }
        }
    }
    L.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return L;
}

} // namespace ts
