#include "edges/EdgeSnap.h"

#include "edges/EdgeImage.h"
#include "geometry/PolylineSimplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ts {

Polyline resampleByLength(const Polyline &line, double spacing, bool closed)
{
    Polyline out;
    if (line.empty() || !(spacing > 0))
        return line;
    const std::size_t n = line.size();
    const std::size_t segments = closed ? n : n - 1;
    double total = 0.0;
    for (std::size_t k = 0; k < segments; ++k)
        total += length(line[(k + 1) % n] - line[k]);
    if (!std::isfinite(total))
        return line;
    if (total <= 0)
        return {line.front()};
    const std::size_t count =
        std::max<std::size_t>(closed ? 3 : 2, static_cast<std::size_t>(std::ceil(total / spacing)) + (closed ? 0 : 1));
    const double step = closed ? total / static_cast<double>(count) : total / static_cast<double>(count - 1);
    out.reserve(count);
    std::size_t segment = 0;
    double segmentStart = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const double s = std::min(total, step * static_cast<double>(i));
        while (segment + 1 < segments && segmentStart + length(line[(segment + 1) % n] - line[segment]) < s) {
            segmentStart += length(line[(segment + 1) % n] - line[segment]);
            ++segment;
        }
        const Vec2 a = line[segment];
        const Vec2 b = line[(segment + 1) % n];
        const double len = length(b - a);
        const double u = len > 0 ? std::clamp((s - segmentStart) / len, 0.0, 1.0) : 0.0;
        out.push_back(a + u * (b - a));
    }
    if (!closed)
        out.back() = line.back();
    return out;
}

namespace {

/// Where segments a-b and c-d cross (not at a shared end), if they do.
bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2 &at)
{
    const Vec2 r = b - a, s = d - c;
    const double denom = cross(r, s);
    if (std::abs(denom) < 1e-12)
        return false;
    const double t = cross(c - a, s) / denom;
    const double u = cross(c - a, r) / denom;
    if (t <= 0 || t >= 1 || u <= 0 || u >= 1)
        return false;
    at = a + t * r;
    return true;
}

} // namespace

Polyline removeLoops(const Polyline &line, bool closed)
{
    Polyline p = line;
    bool changed = true;
    // Segments before `start` crossed nothing when they were checked; after a
    // cut only the new segments can, so the search resumes just before it.
    std::size_t start = 0;
    while (changed && p.size() >= 4) {
        changed = false;
        const std::size_t n = p.size();
        const std::size_t segments = closed ? n : n - 1;
        for (std::size_t i = std::min(start, segments); i < segments && !changed; ++i) {
            const Vec2 a = p[i], b = p[(i + 1) % n];
            // Bounding box of a-b, to skip most pairs quickly.
            const double minX = std::min(a.x, b.x), maxX = std::max(a.x, b.x);
            const double minY = std::min(a.y, b.y), maxY = std::max(a.y, b.y);
            for (std::size_t j = i + 2; j < segments; ++j) {
                if (closed && i == 0 && j == segments - 1)
                    continue; // neighbours across the closing point
                const Vec2 c = p[j], d = p[(j + 1) % n];
                if (std::max(c.x, d.x) < minX || std::min(c.x, d.x) > maxX || std::max(c.y, d.y) < minY
                    || std::min(c.y, d.y) > maxY)
                    continue;
                Vec2 at;
                if (!crossing(a, b, c, d, at))
                    continue;
                // The loop is points i+1..j; on a closed line its other side
                // is j+1..i (around), and the smaller one goes.
                const std::size_t inner = j - i;
                Polyline next;
                if (!closed || inner <= n - inner) {
                    next.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i + 1));
                    next.push_back(at);
                    next.insert(next.end(), p.begin() + static_cast<std::ptrdiff_t>(j + 1), p.end());
                } else {
                    next.push_back(at);
                    next.insert(next.end(), p.begin() + static_cast<std::ptrdiff_t>(i + 1),
                                p.begin() + static_cast<std::ptrdiff_t>(j + 1));
                }
                p = std::move(next);
                changed = true;
                start = (!closed || inner <= n - inner) && i > 0 ? i - 1 : 0;
                break;
            }
        }
    }
    return p;
}

namespace {

/// One pass of removeSpurs.
Polyline removeSpursOnce(const Polyline &line, bool closed, double width)
{
    const std::size_t n = line.size();
    if (n < (closed ? 6u : 4u))
        return line;
    constexpr std::size_t kWindow = 40;
    std::vector<char> dropped(n, 0);
    const std::size_t last = closed ? n : n - 1;
    for (std::size_t i = 0; i < last; ++i) {
        if (dropped[i])
            continue;
        // The farthest j within the window that comes back to i.
        std::size_t best = 0;
        double arc = 0, area = 0;
        for (std::size_t k = 1; k <= kWindow && k < n - 1; ++k) {
            const std::size_t j = (i + k) % n;
            if (!closed && i + k >= n)
                break;
            const Vec2 a = line[(i + k - 1) % n], b = line[j];
            arc += length(b - a);
            area += cross(a - line[i], b - line[i]);
            if (k >= 3 && length(line[j] - line[i]) < width && std::abs(area) / 2 < width * arc / 2)
                best = k;
        }
        if (best == 0)
            continue;
        // Keep at least a triangle.
        std::size_t kept = 0;
        for (char d : dropped)
            kept += !d;
        if (kept - (best - 1) < 3)
            continue;
        for (std::size_t k = 1; k < best; ++k)
            dropped[(i + k) % n] = 1;
    }
    Polyline out;
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
        if (!dropped[k])
            out.push_back(line[k]);
    return out;
}

} // namespace

Polyline removeSpurs(const Polyline &line, bool closed, double width)
{
    // A cut spur leaves its base, which may be a shorter spur: again, until
    // nothing changes (a few passes).
    Polyline out = line;
    for (int pass = 0; pass < 8; ++pass) {
        Polyline next = removeSpursOnce(out, closed, width);
        if (next.size() == out.size())
            break;
        out = std::move(next);
    }
    return out;
}

namespace {

constexpr double kStep = 0.25; // offset step, image pixels
constexpr int kMaxJump = 4; // offset steps between neighbours: 1 px per px of line
constexpr double kCap = 1.5; // an edge counts at most 1.5 times the line's typical edge
constexpr double kMaxSamples = 250000;

/// Unit normals of the samples, from tangents over +-w samples (so that the
/// corners of a rough polygon do not swing them).
std::vector<Vec2> normalsOf(const Polyline &p, bool closed, int w)
{
    const int n = static_cast<int>(p.size());
    std::vector<Vec2> normals(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        int a = i - w, b = i + w;
        if (closed) {
            a = ((a % n) + n) % n;
            b = b % n;
        } else {
            a = std::max(a, 0);
            b = std::min(b, n - 1);
        }
        Vec2 t = p[static_cast<std::size_t>(b)] - p[static_cast<std::size_t>(a)];
        double len = length(t);
        if (len <= 0 && i + 1 < n) {
            t = p[static_cast<std::size_t>(i + 1)] - p[static_cast<std::size_t>(i)];
            len = length(t);
        }
        normals[static_cast<std::size_t>(i)] = len > 0 ? Vec2{-t.y / len, t.x / len} : Vec2{0, 0};
    }
    return normals;
}

/// Viterbi over the samples from `first` on (all n of them, wrapping when
/// closed), with the first sample's state fixed to `fixedFirst` when >= 0 and
/// the last's to `fixedLast` when >= 0; `closeTo` >= 0 adds the loop's
/// closing transition from the last sample to that state. Returns the state
/// of each sample (indexed by sample, not by visit order).
std::vector<int> viterbi(const std::vector<float> &unary, int n, int states, int first, int fixedFirst, int fixedLast,
                         int closeTo, double smoothness)
{
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<float> cost(static_cast<std::size_t>(states)), next(static_cast<std::size_t>(states));
    std::vector<std::int16_t> from(static_cast<std::size_t>(n) * static_cast<std::size_t>(states), -1);
    std::vector<float> pair(static_cast<std::size_t>(kMaxJump + 1));
    for (int d = 0; d <= kMaxJump; ++d)
        pair[static_cast<std::size_t>(d)] = static_cast<float>(smoothness * (d * kStep) * (d * kStep));
    auto unaryAt = [&](int sample, int s) {
        return unary[static_cast<std::size_t>(sample) * static_cast<std::size_t>(states) + static_cast<std::size_t>(s)];
    };
    for (int s = 0; s < states; ++s)
        cost[static_cast<std::size_t>(s)] = (fixedFirst >= 0 && s != fixedFirst) ? kInf : unaryAt(first, s);
    for (int v = 1; v < n; ++v) {
        const int sample = (first + v) % n;
        for (int s = 0; s < states; ++s) {
            float best = kInf;
            int arg = -1;
            for (int d = -kMaxJump; d <= kMaxJump; ++d) {
                const int r = s + d;
                if (r < 0 || r >= states)
                    continue;
                const float c = cost[static_cast<std::size_t>(r)] + pair[static_cast<std::size_t>(std::abs(d))];
                if (c < best) {
                    best = c;
                    arg = r;
                }
            }
            next[static_cast<std::size_t>(s)] = best + unaryAt(sample, s);
            from[static_cast<std::size_t>(v) * static_cast<std::size_t>(states) + static_cast<std::size_t>(s)] =
                static_cast<std::int16_t>(arg);
        }
        std::swap(cost, next);
    }
    int state = -1;
    float best = kInf;
    for (int s = 0; s < states; ++s) {
        if (fixedLast >= 0 && s != fixedLast)
            continue;
        float c = cost[static_cast<std::size_t>(s)];
        if (closeTo >= 0) {
            const int d = std::abs(s - closeTo);
            c = d <= kMaxJump ? c + pair[static_cast<std::size_t>(d)] : kInf;
        }
        if (c < best) {
            best = c;
            state = s;
        }
    }
    std::vector<int> result(static_cast<std::size_t>(n), (states - 1) / 2);
    if (state < 0)
        return result; // no feasible path: leave the line where it is
    for (int v = n - 1; v >= 0; --v) {
        result[static_cast<std::size_t>((first + v) % n)] = state;
        if (v > 0)
            state =
                from[static_cast<std::size_t>(v) * static_cast<std::size_t>(states) + static_cast<std::size_t>(state)];
    }
    return result;
}

} // namespace

namespace {

/// One pass of the programme; the dense result (a sample a pixel).
Polyline snapOnce(const EdgeImage &edges, const Polyline &line, const EdgeSnapOptions &options, int w)
{
    const std::size_t minimum = options.closed ? 3 : 2;
    if (line.size() < minimum || edges.isEmpty() || !(options.distance > 0))
        return line;
    // A sample a pixel, or fewer on a line so long (a zig-zag over a huge
    // photo) that the programme would need more than ~100 MB.
    double total = 0;
    for (std::size_t k = 0; k + 1 < line.size() + (options.closed ? 1 : 0); ++k)
        total += length(line[(k + 1) % line.size()] - line[k]);
    const double spacing = std::max(1.0, total / kMaxSamples);
    Polyline samples = resampleByLength(line, spacing, options.closed);
    if (samples.size() < minimum)
        return line;
    const int n = static_cast<int>(samples.size());
    const int half = std::max(1, static_cast<int>(std::ceil(options.distance / kStep)));
    const int states = 2 * half + 1;
    const std::vector<Vec2> normals = normalsOf(samples, options.closed, w);

    // Colour change across each sample at each offset.
    std::vector<float> strength(static_cast<std::size_t>(n) * static_cast<std::size_t>(states));
    std::vector<float> bestOfSample(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        float best = 0;
        const Vec2 p = samples[static_cast<std::size_t>(i)];
        const Vec2 nrm = normals[static_cast<std::size_t>(i)];
        for (int s = 0; s < states; ++s) {
            const float e = static_cast<float>(edges.strengthAcross(p + ((s - half) * kStep) * nrm, nrm));
            strength[static_cast<std::size_t>(i) * static_cast<std::size_t>(states) + static_cast<std::size_t>(s)] = e;
            best = std::max(best, e);
        }
        bestOfSample[static_cast<std::size_t>(i)] = best;
    }
    std::vector<float> sorted = bestOfSample;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    // Never below a faint edge (5 levels of 255 a pixel): on a flat photo
    // noise does not become an edge.
    const float reference = std::max(sorted[static_cast<std::size_t>(n / 2)], 0.02f);

    std::vector<float> unary(strength.size());
    for (int i = 0; i < n; ++i)
        for (int s = 0; s < states; ++s) {
            const std::size_t k =
                static_cast<std::size_t>(i) * static_cast<std::size_t>(states) + static_cast<std::size_t>(s);
            const double offset = std::abs(s - half) * kStep;
            unary[k] = static_cast<float>(-std::min<double>(strength[k] / reference, kCap)
                                          + options.prior * offset / options.distance);
        }

    std::vector<int> chosen;
    if (options.closed) {
        // Start where the edge is clearest, then close the loop on that state.
        const int start =
            static_cast<int>(std::max_element(bestOfSample.begin(), bestOfSample.end()) - bestOfSample.begin());
        const std::vector<int> open = viterbi(unary, n, states, start, -1, -1, -1, options.smoothness);
        const int fixed = open[static_cast<std::size_t>(start)];
        chosen = viterbi(unary, n, states, start, fixed, -1, fixed, options.smoothness);
    } else {
        const int end = options.keepEnds ? half : -1;
        chosen = viterbi(unary, n, states, 0, end, end, -1, options.smoothness);
    }

    Polyline out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const int s = chosen[static_cast<std::size_t>(i)];
        double t = (s - half) * kStep;
        const bool fixedEnd = options.keepEnds && !options.closed && (i == 0 || i == n - 1);
        if (!fixedEnd && s > 0 && s < states - 1) {
            const float *e = &strength[static_cast<std::size_t>(i) * static_cast<std::size_t>(states)];
            const double l = e[s - 1], c = e[s], r = e[s + 1];
            const double denom = l - 2 * c + r;
            if (c >= l && c >= r && denom < 0)
                t += kStep * std::clamp(0.5 * (l - r) / denom, -0.5, 0.5);
        }
        out[static_cast<std::size_t>(i)] =
            samples[static_cast<std::size_t>(i)] + t * normals[static_cast<std::size_t>(i)];
    }
    return out;
}

} // namespace

Polyline snapToEdges(const EdgeImage &edges, const Polyline &lineIn, const EdgeSnapOptions &optionsIn)
{
    const std::size_t minimum = optionsIn.closed ? 3 : 2;
    if (lineIn.size() < minimum || edges.isEmpty() || !(optionsIn.distance > 0) || std::isnan(optionsIn.distance))
        return lineIn;
    for (const Vec2 &p : lineIn)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return lineIn; // not a line: left for the caller to refuse
    // At most 200 px: the programme's states grow with the distance.
    const EdgeSnapOptions options = [&] {
        EdgeSnapOptions o = optionsIn;
        o.distance = std::min(o.distance, 200.0);
        return o;
    }();
    // Beyond the photo by more than the distance there is nothing to snap
    // to: the points are held there, which also bounds the line's length.
    const double m = options.distance + 1;
    Polyline line = lineIn;
    for (Vec2 &p : line)
        p = {std::clamp(p.x, -m, edges.width() + m), std::clamp(p.y, -m, edges.height() + m)};
    // Normals from tangents over about half the distance, so that the
    // corners of a rough polygon do not swing them; then, when the line may
    // have moved far, a second pass within 2 px with the snapped line's own
    // normals (they follow the object's corners).
    const int w = std::clamp(static_cast<int>(std::lround(options.distance / 2)), 2, 8);
    Polyline out = snapOnce(edges, line, options, w);
    if (options.distance > 2) {
        EdgeSnapOptions fine = options;
        fine.distance = 2;
        out = snapOnce(edges, out, fine, 2);
    }
    out = removeSpurs(removeLoops(out, options.closed), options.closed);
    if (options.simplifyTolerance > 0 && out.size() >= 3) {
        SimplifyOptions simplify;
        simplify.tolerance = options.simplifyTolerance;
        simplify.closed = options.closed;
        out = simplifyPolyline(out, simplify);
    }
    return out;
}

} // namespace ts
