#include "geometry/Subregions.h"

namespace ts {

// Two passes over the grid with union-find on horizontal runs: pass 1 gives
// every maximal run of right-linked pixels a provisional id (runs are created
// in row-major order) and unites it with the runs above it that it is linked
// down to; pass 2 numbers the roots in the order of their first run, which is
// the order of each component's first pixel. Sequential memory access only.
int labelSubregions(RegionGrid &g)
{
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    g.label.assign(n, -1);
    g.subregionCount = 0;
    if (n == 0)
        return 0;
    const size_t w = static_cast<size_t>(g.width);

    std::vector<std::int32_t> parent; // union-find over runs; parent <= self
    parent.reserve(static_cast<size_t>(g.height) * 4);
    const auto find = [&parent](std::int32_t x) {
        while (parent[static_cast<size_t>(x)] != x) {
            const std::int32_t up = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
            parent[static_cast<size_t>(x)] = up; // path halving
            x = up;
        }
        return x;
    };
    const auto unite = [&](std::int32_t a, std::int32_t b) {
        a = find(a);
        b = find(b);
        if (a < b)
            parent[static_cast<size_t>(b)] = a;
        else if (b < a)
            parent[static_cast<size_t>(a)] = b;
    };

    std::int32_t *label = g.label.data();
    const std::uint8_t *inside = g.inside.data();
    const std::uint8_t *right = g.linkRight.data();
    const std::uint8_t *down = g.linkDown.data();
    for (size_t j = 0; j < static_cast<size_t>(g.height); ++j) {
        const size_t row = j * w;
        std::int32_t run = -1;
        for (size_t i = 0; i < w; ++i) {
            const size_t k = row + i;
            if (!inside[k]) {
                run = -1;
                continue;
            }
            if (i == 0 || !right[k - 1]) {
                run = static_cast<std::int32_t>(parent.size());
                parent.push_back(run);
            }
            label[k] = run;
            if (j > 0 && down[k - w] && label[k - w] != run)
                unite(run, label[k - w]);
        }
    }

    std::vector<std::int32_t> finalOf(parent.size(), -1);
    std::int32_t count = 0;
    for (size_t r = 0; r < parent.size(); ++r) {
        const std::int32_t root = find(static_cast<std::int32_t>(r));
        if (finalOf[static_cast<size_t>(root)] < 0)
            finalOf[static_cast<size_t>(root)] = count++;
        finalOf[r] = finalOf[static_cast<size_t>(root)];
    }
    for (size_t k = 0; k < n; ++k)
        if (label[k] >= 0)
            label[k] = finalOf[static_cast<size_t>(label[k])];
    g.subregionCount = count;
    return count;
}

} // namespace ts
