#include "geometry/Subregions.h"

namespace ts {

int labelSubregions(RegionGrid &g)
{
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    g.label.assign(n, -1);
    g.subregionCount = 0;
    if (n == 0)
        return 0;
    const int w = g.width;
    std::vector<std::int32_t> queue;
    queue.reserve(n < 4096 ? n : 4096);
    for (size_t start = 0; start < n; ++start) {
        if (!g.inside[start] || g.label[start] >= 0)
            continue;
        const std::int32_t id = g.subregionCount++;
        g.label[start] = id;
        queue.clear();
        queue.push_back(static_cast<std::int32_t>(start));
        for (size_t head = 0; head < queue.size(); ++head) {
            const size_t k = static_cast<size_t>(queue[head]);
            const int i = static_cast<int>(k % static_cast<size_t>(w));
            const auto visit = [&](size_t m) {
                if (g.label[m] < 0) {
                    g.label[m] = id;
                    queue.push_back(static_cast<std::int32_t>(m));
                }
            };
            if (g.linkRight[k])
                visit(k + 1);
            if (i > 0 && g.linkRight[k - 1])
                visit(k - 1);
            if (g.linkDown[k])
                visit(k + static_cast<size_t>(w));
            if (k >= static_cast<size_t>(w) && g.linkDown[k - static_cast<size_t>(w)])
                visit(k - static_cast<size_t>(w));
        }
    }
    return g.subregionCount;
}

} // namespace ts
