// NormalSolver: the set-up for a grid (setGrid): the fine topology, the
// aggregates and prolongations of every level, and the W-free operators.

#include "normals/detail/NormalSolverImpl.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ts {

namespace {

// Disjoint sets of nodes whose root is always the smallest member, so that
// the aggregates are numbered in the order of their first node.
struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(int n)
        : parent(static_cast<size_t>(n))
    {
        std::iota(parent.begin(), parent.end(), 0);
    }
    int find(int a)
    {
        while (parent[static_cast<size_t>(a)] != a) {
            parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
            a = parent[static_cast<size_t>(a)];
        }
        return a;
    }
    void unite(int a, int b)
    {
        const int ra = find(a), rb = find(b);
        if (ra != rb)
            parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
};

} // namespace

void NormalSolver::Impl::buildTopology()
{
    const auto t0 = Clock::now();
    const RegionGrid &grid = this->grid();
    levels.clear();
    levels.reserve(32); // (levels are built in place: a Level copies on a move)
    release(fineAgg);
    hasSystem = false;
    const int W = grid.width;
    const size_t npix = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    // The fine level straight from the grid's links: nodes in row-major
    // order, and level 1's aggregates (the linked nodes of each 2 x 2 block)
    // and link graph, with no fine link Laplacian.
    std::vector<int> node(npix, -1), pixel;
    pixel.reserve(static_cast<size_t>(std::max<long long>(0, grid.pixelCount)));
    for (size_t p = 0; p < npix; ++p)
        if (grid.inside[p]) {
            node[p] = static_cast<int>(pixel.size());
            pixel.push_back(static_cast<int>(p));
        }
    levels.emplace_back();
    levels.back().n = static_cast<int>(pixel.size());
    // Linked neighbours of node a to the right and below (the links b > a).
    auto forEachLaterLink = [&](int a, auto &&f) {
        const auto q = static_cast<size_t>(pixel[static_cast<size_t>(a)]);
        if (grid.linkRight[q] && static_cast<int>(q % static_cast<size_t>(W)) + 1 < W)
            f(node[q + 1]);
        if (grid.linkDown[q] && q + static_cast<size_t>(W) < npix)
            f(node[q + static_cast<size_t>(W)]);
    };
    const int maxCoarse = std::max(1, options.coarsestSize);
    if (levels.front().n > maxCoarse) {
        const int n = levels.front().n;
        auto block = [&](int a) {
            const int p = pixel[static_cast<size_t>(a)];
            return std::pair{(p % W) >> 1, (p / W) >> 1};
        };
        // Union-find over links inside the same block (roots are the smallest node).
        UnionFind sets(n);
        for (int a = 0; a < n; ++a) {
            const auto ba = block(a);
            forEachLaterLink(a, [&](int b) {
                if (block(b) != ba)
                    return;
                sets.unite(a, b);
            });
        }
        std::vector<int> agg(static_cast<size_t>(n), -1);
        int nc = 0;
        for (int a = 0; a < n; ++a) {
            const int r = sets.find(a);
            if (agg[static_cast<size_t>(r)] < 0)
                agg[static_cast<size_t>(r)] = nc++;
            agg[static_cast<size_t>(a)] = agg[static_cast<size_t>(r)];
        }
        sets = UnionFind(0);
        if (nc <= n * 9 / 10) {
            // The aggregate graph P0^T L P0 of the fine link Laplacian L: minus
            // the links between two aggregates, and on the diagonal the links
            // leaving one (zeros dropped), rows in order with sorted columns.
            levels.emplace_back();
            Level &c = levels.back();
            c.n = nc;
            c.bx.resize(static_cast<size_t>(nc));
            c.by.resize(static_cast<size_t>(nc));
            std::vector<int> start(static_cast<size_t>(nc) + 1, 0), members(static_cast<size_t>(n));
            for (int a = n; a-- > 0;) {
                // (each aggregate's block is that of its first node)
                const auto [bx, by] = block(a);
                c.bx[static_cast<size_t>(agg[static_cast<size_t>(a)])] = bx;
                c.by[static_cast<size_t>(agg[static_cast<size_t>(a)])] = by;
                ++start[static_cast<size_t>(agg[static_cast<size_t>(a)]) + 1];
            }
            for (int I = 0; I < nc; ++I)
                start[static_cast<size_t>(I) + 1] += start[static_cast<size_t>(I)];
            c.pixels.resize(static_cast<size_t>(nc));
            for (int I = 0; I < nc; ++I)
                c.pixels[static_cast<size_t>(I)] = start[static_cast<size_t>(I) + 1] - start[static_cast<size_t>(I)];
            {
                std::vector<int> next(start.begin(), start.end() - 1);
                for (int a = 0; a < n; ++a)
                    members[static_cast<size_t>(next[static_cast<size_t>(agg[static_cast<size_t>(a)])]++)] = a;
            }
            std::vector<std::pair<int, int>> row; // (aggregate, links to it)
            std::vector<int> cp(static_cast<size_t>(nc) + 1, 0), ci;
            std::vector<double> cv;
            ci.reserve(static_cast<size_t>(nc) * 5);
            cv.reserve(static_cast<size_t>(nc) * 5);
            for (int I = 0; I < nc; ++I) {
                row.clear();
                int leaving = 0;
                for (int m = start[static_cast<size_t>(I)]; m < start[static_cast<size_t>(I) + 1]; ++m) {
                    const int a = members[static_cast<size_t>(m)];
                    const auto q = static_cast<size_t>(pixel[static_cast<size_t>(a)]);
                    auto link = [&](int b) {
                        const int J = agg[static_cast<size_t>(b)];
                        if (J == I)
                            return;
                        ++leaving;
                        for (auto &e : row)
                            if (e.first == J) {
                                ++e.second;
                                return;
                            }
                        row.emplace_back(J, 1);
                    };
                    if (q >= static_cast<size_t>(W) && grid.linkDown[q - static_cast<size_t>(W)])
                        link(node[q - static_cast<size_t>(W)]);
                    if (q % static_cast<size_t>(W) > 0 && grid.linkRight[q - 1])
                        link(node[q - 1]);
                    forEachLaterLink(a, link);
                }
                if (leaving > 0)
                    row.emplace_back(I, -leaving);
                std::sort(row.begin(), row.end());
                for (const auto &[J, links] : row) {
                    ci.push_back(J);
                    cv.push_back(-static_cast<double>(links));
                }
                cp[static_cast<size_t>(I) + 1] = static_cast<int>(ci.size());
            }
            c.L.resize(nc, nc);
            c.L.resizeNonZeros(static_cast<Eigen::Index>(ci.size()));
            std::copy(cp.begin(), cp.end(), c.L.outerIndexPtr());
            std::copy(ci.begin(), ci.end(), c.L.innerIndexPtr());
            std::copy(cv.begin(), cv.end(), c.L.valuePtr());
            fineAgg = std::move(agg); // P_0 is computed from these and the links (FineProlongation)
        }
    }
    release(node);

    // Positions (fine pixels) of the nodes of the level being coarsened:
    // pixels, then the centroids of the aggregates (makeRowAffine).
    std::vector<double> posX, posY;
    if (levels.size() > 1) {
        const AggregateCentres centres =
            aggregateCentres(levels.front().n, fineAgg.data(), levels[1].n, [&](int a, double &x, double &y) {
                x = pixel[static_cast<size_t>(a)] % W;
                y = pixel[static_cast<size_t>(a)] / W;
            });
        posX = centres.x;
        posY = centres.y;
    }
    release(pixel);
    // Coarsening of the coarse levels: aggregate the linked nodes of each 2 x 2 block.
    while (levels.size() >= 2 && levels.back().n > maxCoarse && levels.size() < 30) {
        SpMat().swap(levels[levels.size() - 2].L); // only the last level's L is needed to go on
        Level &f = levels.back();
        const int n = f.n;
        // Union-find over links inside the same parent block.
        UnionFind sets(n);
        for (int a = 0; a < n; ++a) {
            const int pa = f.bx[static_cast<size_t>(a)] >> 1, qa = f.by[static_cast<size_t>(a)] >> 1;
            for (SpMat::InnerIterator it(f.L, a); it; ++it) {
                const int b = static_cast<int>(it.col());
                if (b <= a || it.value() == 0.0)
                    continue;
                if ((f.bx[static_cast<size_t>(b)] >> 1) != pa || (f.by[static_cast<size_t>(b)] >> 1) != qa)
                    continue;
                sets.unite(a, b);
            }
        }
        std::vector<int> agg(static_cast<size_t>(n), -1);
        Level c;
        for (int a = 0; a < n; ++a) {
            const int r = sets.find(a);
            if (agg[static_cast<size_t>(r)] < 0) {
                agg[static_cast<size_t>(r)] = c.n++;
                c.bx.push_back(f.bx[static_cast<size_t>(a)] >> 1);
                c.by.push_back(f.by[static_cast<size_t>(a)] >> 1);
            }
            agg[static_cast<size_t>(a)] = agg[static_cast<size_t>(r)];
        }
        sets = UnionFind(0);
        if (c.n > n * 9 / 10)
            break; // no useful coarsening left (e.g. a thin, split-up region)
        c.pixels.assign(static_cast<size_t>(c.n), 0);
        for (int a = 0; a < n; ++a)
            c.pixels[static_cast<size_t>(agg[static_cast<size_t>(a)])] += f.pixels[static_cast<size_t>(a)];
        AggregateCentres centres = aggregateCentres(n, agg.data(), c.n, [&](int a, double &x, double &y) {
            x = posX[static_cast<size_t>(a)];
            y = posY[static_cast<size_t>(a)];
        });
        // Smoothed prolongation P = (I - omega D^-1 L) P0, omega = kOmega
        // (affine fields reproduced on regular parts), P0 the piecewise-constant
        // one (node -> its aggregate), built row by row: row a has
        // 1 - omega (1 if a has no link) in agg(a) and omega |L_aj| / L_aa in
        // agg(j) for every linked j. L couples linked nodes only. (Not stored
        // for the fine level: FineProlongation computes its rows when needed.)
        if (levels.size() > 1) {
            const double omega = kOmega;
            const double spacing = static_cast<double>(1 << std::min<size_t>(levels.size() - 1, 20));
            const int *lp = f.L.outerIndexPtr(), *li = f.L.innerIndexPtr();
            const double *lv = f.L.valuePtr();
            CsrF &P = f.P;
            P.rows = n;
            P.cols = c.n;
            P.ptr.assign(static_cast<size_t>(n) + 1, 0);
            {
                // Exact size: count first (each row: its own aggregate and its neighbours').
                size_t bound = 0;
                for (int a = 0; a < n; ++a)
                    bound += static_cast<size_t>(lp[a + 1] - lp[a]) + 1;
                P.col.reserve(bound);
                P.val.reserve(bound);
            }
            // The bilinear row (Prolongation.h, kBilinear) of node a when a,
            // its neighbours outside its block across and up or down and the
            // one diagonally across are whole blocks of this level, linked in
            // a square along whole edges, in whole blocks of the next level.
            const int level = static_cast<int>(levels.size()) - 1;
            const long long whole = 1LL << (2 * level), wholeCoarse = whole * 4;
            const double wholeEdge = -static_cast<double>(1 << level);
            auto bilinearRow = [&](int a, std::vector<std::pair<int, double>> &row) {
                if (f.pixels[static_cast<size_t>(a)] != whole)
                    return false;
                const int sx = (f.bx[static_cast<size_t>(a)] & 1) ? 1 : -1;
                const int sy = (f.by[static_cast<size_t>(a)] & 1) ? 1 : -1;
                // The whole node linked to `from` at block offset (dx, dy), or -1.
                auto neighbour = [&](int from, int dx, int dy) {
                    const int x = f.bx[static_cast<size_t>(from)] + dx, y = f.by[static_cast<size_t>(from)] + dy;
                    for (int e = lp[from]; e < lp[from + 1]; ++e) {
                        const int b = li[e];
                        if (b != from && lv[e] == wholeEdge && f.pixels[static_cast<size_t>(b)] == whole
                            && f.bx[static_cast<size_t>(b)] == x && f.by[static_cast<size_t>(b)] == y)
                            return b;
                    }
                    return -1;
                };
                const int h = neighbour(a, sx, 0), v = neighbour(a, 0, sy);
                const int dg = h >= 0 ? neighbour(h, 0, sy) : -1;
                if (v < 0 || dg < 0 || neighbour(v, sx, 0) != dg)
                    return false;
                const int J[4] = {agg[static_cast<size_t>(a)], agg[static_cast<size_t>(h)], agg[static_cast<size_t>(v)],
                                  agg[static_cast<size_t>(dg)]};
                for (const int j : J)
                    if (c.pixels[static_cast<size_t>(j)] != wholeCoarse)
                        return false;
                row.assign({{J[0], kBilinear[0]}, {J[1], kBilinear[1]}, {J[2], kBilinear[1]}, {J[3], kBilinear[2]}});
                return true;
            };
            std::vector<std::pair<int, double>> ent;
            ent.reserve(8);
            for (int a = 0; a < n; ++a) {
                if (!bilinearRow(a, ent)) {
                    double dd = 0.0;
                    for (int e = lp[a]; e < lp[a + 1]; ++e)
                        if (li[e] == a)
                            dd = lv[e];
                    const double sc = dd > 0.0 ? omega / dd : 0.0;
                    ent.clear();
                    auto add = [&](int J, double v) {
                        for (auto &x : ent)
                            if (x.first == J) {
                                x.second += v;
                                return;
                            }
                        ent.emplace_back(J, v);
                    };
                    bool diagDone = false;
                    for (int e = lp[a]; e <= lp[a + 1]; ++e) {
                        const int cl = e < lp[a + 1] ? li[e] : n;
                        if (!diagDone && cl >= a) {
                            add(agg[static_cast<size_t>(a)], 1.0 - sc * dd);
                            diagDone = true;
                        }
                        if (e < lp[a + 1] && cl != a && lv[e] != 0.0)
                            add(agg[static_cast<size_t>(cl)], -sc * lv[e]);
                    }
                    makeRowAffine(ent, posX[static_cast<size_t>(a)], posY[static_cast<size_t>(a)], spacing, centres,
                                  [&](std::vector<std::pair<int, double>> &row) {
                                      // The aggregates of the nodes within two links of a.
                                      auto visit = [&](int b) { addAggregate(row, agg[static_cast<size_t>(b)]); };
                                      for (int e = lp[a]; e < lp[a + 1]; ++e) {
                                          if (li[e] == a || lv[e] == 0.0)
                                              continue;
                                          const int b = li[e];
                                          visit(b);
                                          for (int g = lp[b]; g < lp[b + 1]; ++g)
                                              if (lv[g] != 0.0)
                                                  visit(li[g]);
                                      }
                                  });
                }
                std::sort(ent.begin(), ent.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
                for (const auto &x : ent)
                    if (x.second != 0.0) {
                        P.col.push_back(x.first);
                        P.val.push_back(static_cast<float>(x.second));
                    }
                P.ptr[static_cast<size_t>(a) + 1] = static_cast<int>(P.col.size());
            }
            P.col.shrink_to_fit();
            P.val.shrink_to_fit();
        }
        // Coarse link Laplacian P0^T L P0: the aggregate graph's.
        {
            std::vector<int> start(static_cast<size_t>(c.n) + 1, 0), members(static_cast<size_t>(n));
            for (int a = 0; a < n; ++a)
                ++start[static_cast<size_t>(agg[static_cast<size_t>(a)]) + 1];
            for (int I = 0; I < c.n; ++I)
                start[static_cast<size_t>(I) + 1] += start[static_cast<size_t>(I)];
            {
                std::vector<int> next(start.begin(), start.end() - 1);
                for (int a = 0; a < n; ++a)
                    members[static_cast<size_t>(next[static_cast<size_t>(agg[static_cast<size_t>(a)])]++)] = a;
            }
            const int *lp = f.L.outerIndexPtr(), *li = f.L.innerIndexPtr();
            const double *lv = f.L.valuePtr();
            c.L = SpMat(c.n, c.n);
            c.L.resizeNonZeros(f.L.nonZeros()); // upper bound
            int *cp = c.L.outerIndexPtr(), *ci = c.L.innerIndexPtr();
            double *cv = c.L.valuePtr();
            std::vector<int> mark(static_cast<size_t>(c.n), -1), cols;
            std::vector<double> acc(static_cast<size_t>(c.n), 0.0);
            int out = 0;
            for (int I = 0; I < c.n; ++I) {
                cols.clear();
                for (int m = start[static_cast<size_t>(I)]; m < start[static_cast<size_t>(I) + 1]; ++m) {
                    const int a = members[static_cast<size_t>(m)];
                    for (int e = lp[a]; e < lp[a + 1]; ++e) {
                        const int J = agg[static_cast<size_t>(li[e])];
                        if (mark[static_cast<size_t>(J)] != I) {
                            mark[static_cast<size_t>(J)] = I;
                            acc[static_cast<size_t>(J)] = 0.0;
                            cols.push_back(J);
                        }
                        acc[static_cast<size_t>(J)] += lv[e];
                    }
                }
                std::sort(cols.begin(), cols.end());
                cp[I] = out;
                for (int J : cols)
                    if (acc[static_cast<size_t>(J)] != 0.0) {
                        ci[out] = J;
                        cv[out] = acc[static_cast<size_t>(J)];
                        ++out;
                    }
            }
            cp[c.n] = out;
            c.L.resizeNonZeros(out);
            c.L.data().squeeze();
        }
        {
            // (in place: a Level's move copies)
            Level &added = levels.emplace_back();
            added.n = c.n;
            added.bx.swap(c.bx);
            added.by.swap(c.by);
            added.pixels.swap(c.pixels);
            added.L.swap(c.L);
        }
        posX.swap(centres.x);
        posY.swap(centres.y);
    }
    for (auto &lv : levels) {
        SpMat().swap(lv.L); // (assigning an empty matrix keeps the old buffer)
        release(lv.bx);
        release(lv.by);
        release(lv.pixels);
    }
    hasBase = false;
    hasTopology = true;
    pendingSetupSeconds += secondsSince(t0);
    buildBase();
}

// The rows of P_0 that do not reproduce affine fields, made to
// (makeRowAffine) and stored; FineProlongation reads them from there.
void NormalSolver::Impl::buildFineProlongationRows(const std::vector<int> &pixel)
{
    fineRows = ProlongationRows{};
    if (levels.size() < 2)
        return;
    const int n = fine.n, W = grid().width;
    const AggregateCentres centres = aggregateCentres(n, fineAgg.data(), levels[1].n, [&](int a, double &x, double &y) {
        x = pixel[static_cast<size_t>(a)] % W;
        y = pixel[static_cast<size_t>(a)] / W;
    });
    const FineProlongation smoothed{fine, fineAgg.data(), nullptr};
    std::vector<std::pair<int, double>> ent;
    ent.reserve(kMaxProlongationRow);
    auto linked = [&](int a, auto &&f) {
        const auto q = static_cast<size_t>(a);
        const std::uint8_t fl = fine.flags[q];
        if (fl & kUp)
            f(fine.up[q]);
        if (fl & kLeft)
            f(a - 1);
        if (fl & kRight)
            f(a + 1);
        if (fl & kDown)
            f(fine.down[q]);
    };
    for (int a = 0; a < n; ++a) {
        if (fine.flags[static_cast<size_t>(a)] & kBilinearRow)
            continue; // (reproduces affine fields already)
        ent.clear();
        smoothed.forEach(a, [&](int J, float v) { ent.emplace_back(J, static_cast<double>(v)); });
        const bool changed =
            makeRowAffine(ent, pixel[static_cast<size_t>(a)] % W, pixel[static_cast<size_t>(a)] / W, 1.0, centres,
                          [&](std::vector<std::pair<int, double>> &row) {
                              auto visit = [&](int b) { addAggregate(row, fineAgg[static_cast<size_t>(b)]); };
                              linked(a, [&](int b) {
                                  visit(b);
                                  linked(b, visit);
                              });
                          });
        if (!changed)
            continue;
        std::sort(ent.begin(), ent.end());
        fine.flags[static_cast<size_t>(a)] |= kProlongationRow;
        fineRows.node.push_back(a);
        for (const auto &[J, w] : ent) {
            fineRows.col.push_back(J);
            fineRows.val.push_back(static_cast<float>(w));
        }
        fineRows.ptr.push_back(static_cast<int>(fineRows.col.size()));
    }
    fineRows.node.shrink_to_fit();
    fineRows.ptr.shrink_to_fit();
    fineRows.col.shrink_to_fit();
    fineRows.val.shrink_to_fit();
}

// Level 1's rows of the regular interior (Galerkin.h): a coarse node whose
// block's surroundings, 4 pixels beyond it on every side (the reach of its
// R row, the fine stencil and the prolongation rows), are all constant fine
// rows with computed prolongation rows in full aggregates.
RegularRows NormalSolver::Impl::regularRows(const std::vector<int> &node, int coarseCount) const
{
    const RegionGrid &grid = this->grid();
    const int W = grid.width, H = grid.height;
    RegularRows r;
    r.blocksW = (W + 1) / 2;
    const int blocksH = (H + 1) / 2;
    r.regular.assign(static_cast<size_t>(coarseCount), 0);
    r.blockX.assign(static_cast<size_t>(coarseCount), -1);
    r.blockY.assign(static_cast<size_t>(coarseCount), -1);
    r.nodeAt.assign(static_cast<size_t>(r.blocksW) * static_cast<size_t>(blocksH), -1);
    std::vector<std::uint8_t> members(static_cast<size_t>(coarseCount), 0);
    for (int a = 0; a < fine.n; ++a)
        ++members[static_cast<size_t>(fineAgg[static_cast<size_t>(a)])];
    // Summed-area table of the good pixels.
    std::vector<int> sat(static_cast<size_t>(W + 1) * static_cast<size_t>(H + 1), 0);
    auto at = [&](int i, int j) -> int & { return sat[static_cast<size_t>(j) * static_cast<size_t>(W + 1) + i]; };
    for (int j = 0; j < H; ++j) {
        int rowSum = 0;
        for (int i = 0; i < W; ++i) {
            const int a = node[static_cast<size_t>(j) * static_cast<size_t>(W) + static_cast<size_t>(i)];
            if (a >= 0) {
                const int I = fineAgg[static_cast<size_t>(a)];
                if (r.blockX[static_cast<size_t>(I)] < 0) {
                    r.blockX[static_cast<size_t>(I)] = i >> 1;
                    r.blockY[static_cast<size_t>(I)] = j >> 1;
                }
                const std::uint8_t fl = fine.flags[static_cast<size_t>(a)];
                rowSum += (fl & kInterior) && (fl & kBilinearRow) && members[static_cast<size_t>(I)] == 4;
            }
            at(i + 1, j + 1) = at(i + 1, j) + rowSum;
        }
    }
    constexpr int reach = 4, side = 2 * reach + 2;
    for (int I = 0; I < coarseCount; ++I) {
        if (members[static_cast<size_t>(I)] != 4)
            continue;
        const int X = r.blockX[static_cast<size_t>(I)], Y = r.blockY[static_cast<size_t>(I)];
        r.nodeAt[static_cast<size_t>(Y) * static_cast<size_t>(r.blocksW) + static_cast<size_t>(X)] = I;
        const int x0 = 2 * X - reach, y0 = 2 * Y - reach, x1 = x0 + side, y1 = y0 + side;
        if (x0 < 0 || y0 < 0 || x1 > W || y1 > H)
            continue;
        r.regular[static_cast<size_t>(I)] = at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0) == side * side;
    }
    return r;
}

namespace {
std::vector<int> diagonalPositions(int n, const int *ptr, const int *col)
{
    std::vector<int> d(static_cast<size_t>(n), -1);
    for (int i = 0; i < n; ++i) {
        const int *b = col + ptr[i], *e = col + ptr[i + 1];
        const int *it = std::lower_bound(b, e, i);
        if (it != e && *it == i)
            d[static_cast<size_t>(i)] = static_cast<int>(it - col);
    }
    return d;
}
} // namespace

double NormalSolver::Impl::fineBaseDiagonal(int a) const
{
    return fine.baseDiagonal(a, baseSmoothness, baseCurvature); // (set by buildBase)
}

// The W-independent part of every level, once per grid (and per smoothness /
// curvature): the fine level's links and special rows, the Galerkin
// projections (with their patterns, which are also those of the full coarse
// operators), and the symbolic analysis of the coarsest factorisation.
void NormalSolver::Impl::buildBase()
{
    const auto t0 = Clock::now();
    const RegionGrid &grid = this->grid();
    const NormalPixelWeights e = pixelWeights();
    hasSystem = false;
    const size_t npix = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    std::vector<int> node(npix, -1), pixel;
    pixel.reserve(static_cast<size_t>(levels.front().n));
    for (size_t p = 0; p < npix; ++p)
        if (grid.inside[p]) {
            node[p] = static_cast<int>(pixel.size());
            pixel.push_back(static_cast<int>(p));
        }
    SpMat().swap(A0);
    release(invDiag0);
    release(rhs0);
    hasA0 = false;
    const int n = levels.front().n;
    {
        // Links of every fine node.
        const int W = grid.width;
        fine = FineTopology{};
        fine.n = n;
        fine.up.assign(static_cast<size_t>(n), -1);
        fine.down.assign(static_cast<size_t>(n), -1);
        fine.flags.assign(static_cast<size_t>(n), 0);
        for (int a = 0; a < n; ++a) {
            const int p = pixel[static_cast<size_t>(a)];
            const auto q = static_cast<size_t>(p);
            std::uint8_t f = 0;
            if (grid.linkRight[q])
                f |= kRight;
            if (p % W > 0 && grid.linkRight[q - 1])
                f |= kLeft;
            if (grid.linkDown[q]) {
                f |= kDown;
                fine.down[static_cast<size_t>(a)] = node[q + static_cast<size_t>(W)];
            }
            if (p >= W && grid.linkDown[q - static_cast<size_t>(W)]) {
                f |= kUp;
                fine.up[static_cast<size_t>(a)] = node[q - static_cast<size_t>(W)];
            }
            fine.flags[static_cast<size_t>(a)] = f;
        }
        // Interior rows: the node and its 4 neighbours have all 4 links.
        for (int a = 0; a < n; ++a) {
            if (!fine.full(a))
                continue;
            if (fine.full(a - 1) && fine.full(a + 1) && fine.full(fine.up[static_cast<size_t>(a)])
                && fine.full(fine.down[static_cast<size_t>(a)]))
                fine.flags[static_cast<size_t>(a)] |= kInterior;
        }
        // Bilinear rows of P_0 (Prolongation.h, kBilinear): the node, its
        // neighbours outside its block across and up or down, and the one
        // diagonally across, linked in a square, in four whole 2 x 2 blocks.
        if (levels.size() > 1) {
            std::vector<std::uint8_t> members(static_cast<size_t>(levels[1].n), 0);
            for (int a = 0; a < n; ++a)
                ++members[static_cast<size_t>(fineAgg[static_cast<size_t>(a)])];
            auto whole = [&](int b) { return members[static_cast<size_t>(fineAgg[static_cast<size_t>(b)])] == 4; };
            for (int a = 0; a < n; ++a) {
                const int p = pixel[static_cast<size_t>(a)];
                const bool right = (p % W) & 1, down = (p / W) & 1;
                const std::uint8_t across = right ? kRight : kLeft, vertical = down ? kDown : kUp;
                if ((fine.flags[static_cast<size_t>(a)] & (across | vertical)) != (across | vertical) || !whole(a))
                    continue;
                const int h = right ? a + 1 : a - 1;
                const int v = down ? fine.down[static_cast<size_t>(a)] : fine.up[static_cast<size_t>(a)];
                if (!(fine.flags[static_cast<size_t>(h)] & vertical) || !(fine.flags[static_cast<size_t>(v)] & across))
                    continue;
                const int dg = down ? fine.down[static_cast<size_t>(h)] : fine.up[static_cast<size_t>(h)];
                if (whole(h) && whole(v) && whole(dg))
                    fine.flags[static_cast<size_t>(a)] |= kBilinearRow;
            }
        }
        const double s = e.smoothness, c = e.curvature;
        fine.cn = static_cast<float>(-s - 8.0 * c);
        fine.cd = static_cast<float>(2.0 * c);
        fine.c2 = static_cast<float>(c);
        // The other rows, from the stencil (off-diagonal entries only).
        const FineStencil st(grid, s, c);
        double r[13];
        fine.specialPtr.push_back(0);
        for (int a = 0; a < n; ++a) {
            if (fine.flags[static_cast<size_t>(a)] & kInterior)
                continue;
            const int p = pixel[static_cast<size_t>(a)];
            st.row(p, 0.0, r);
            fine.specialNode.push_back(a);
            for (int k = 0; k < 13; ++k)
                if (k != 6 && r[k] != 0.0) {
                    fine.specialCol.push_back(
                        node[static_cast<size_t>(p + FineStencil::OY[k] * W + FineStencil::OX[k])]);
                    fine.specialVal.push_back(static_cast<float>(r[k]));
                }
            fine.specialPtr.push_back(static_cast<int>(fine.specialCol.size()));
        }
        fine.specialNode.shrink_to_fit();
        fine.specialPtr.shrink_to_fit();
        fine.specialCol.shrink_to_fit();
        fine.specialVal.shrink_to_fit();
        fine.invDiag.assign(static_cast<size_t>(n), 0.0f); // buildOperators sets them
        if (!options.lowMemory)
            fine.diag.assign(static_cast<size_t>(n), 0.0f);
        ringMask = fineRingMask(fine);
        buildFineProlongationRows(pixel);
    }
    size_t maxCoarse = 0;
    if (levels.size() == 1) {
        // One level: the coarsest factorisation is of the fine operator itself.
        const SpMat A = assembleFineOperator(grid, node, pixel, nullptr, e.smoothness, e.curvature);
        coarseA = Eigen::SparseMatrix<double>(A.rows(), A.cols());
        coarseA.resizeNonZeros(A.nonZeros());
        std::copy(A.outerIndexPtr(), A.outerIndexPtr() + A.rows() + 1, coarseA.outerIndexPtr());
        std::copy(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), coarseA.innerIndexPtr());
        std::fill(coarseA.valuePtr(), coarseA.valuePtr() + A.nonZeros(), 0.0);
        coarse.analyzePattern(coarseA);
    } else {
        for (size_t l = 1; l < levels.size(); ++l) {
            Level &f = levels[l - 1], &c = levels[l];
            if (l == 1)
                f.P = P0().materialise(c.n); // the same values the V-cycle computes on the fly
            const CsrF R = transposeCsr(f.P); // only while projecting
            if (l == 1) {
                const RegularRows regular = options.regularStencilRows ? regularRows(node, c.n) : RegularRows{};
                galerkinStructural(R, FineRows{fine, e.smoothness, e.curvature}, f.P, c.ptr, c.col, c.abar,
                                   options.regularStencilRows ? &regular : nullptr);
                if (options.lowMemory)
                    f.P = CsrF{}; // recomputed where used
            } else
                galerkinStructural(R, CsrRows<double>{Csr<double>{f.n, f.ptr.data(), f.col.data(), f.abar.data()}}, f.P,
                                   c.ptr, c.col, c.abar);
            c.af.assign(c.abar.size(), 0.0);
            c.invDf.assign(static_cast<size_t>(c.n), 0.0);
            c.diag = diagonalPositions(c.n, c.ptr.data(), c.col.data());
            maxCoarse = std::max(maxCoarse, static_cast<size_t>(c.n));
        }
        // Coarsest level: its pattern is symmetric, so its CSR arrays are also
        // those of the column-major matrix Eigen factorises.
        const Level &c = levels.back();
        coarseA = Eigen::SparseMatrix<double>(c.n, c.n);
        const int nnz = c.ptr[static_cast<size_t>(c.n)];
        coarseA.resizeNonZeros(nnz);
        std::copy(c.ptr.begin(), c.ptr.begin() + c.n + 1, coarseA.outerIndexPtr());
        std::copy(c.col.begin(), c.col.begin() + nnz, coarseA.innerIndexPtr());
        std::fill(coarseA.valuePtr(), coarseA.valuePtr() + nnz, 0.0);
        coarse.analyzePattern(coarseA);
    }
    scatter.assign(maxCoarse, -1);
    hasBase = true;
    baseSmoothness = e.smoothness;
    baseCurvature = e.curvature;
    pendingSetupSeconds += secondsSince(t0);
}

} // namespace ts
