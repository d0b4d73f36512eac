#include "geometry/Orientation.h"

#include <cmath>

namespace ts {
namespace {

// Error-free transformations (Knuth / Dekker / Shewchuk). Each returns the
// rounded result in `x` and the exact rounding error in `y`: a op b = x + y.
inline void twoSum(double a, double b, double &x, double &y)
{
    x = a + b;
    const double bv = x - a;
    const double av = x - bv;
    y = (a - av) + (b - bv);
}

inline void twoDiff(double a, double b, double &x, double &y)
{
    x = a - b;
    const double bv = a - x;
    const double av = x + bv;
    y = (a - av) + (bv - b);
}

inline void twoProduct(double a, double b, double &x, double &y)
{
    x = a * b;
    y = std::fma(a, b, -x);
}

// Adds b to the nonoverlapping expansion e[0..n) (increasing magnitude),
// in place; returns the new length (n + 1).
inline int growExpansion(double *e, int n, double b)
{
    double q = b;
    for (int i = 0; i < n; ++i) {
        double sum, err;
        twoSum(q, e[i], sum, err);
        e[i] = err;
        q = sum;
    }
    e[n] = q;
    return n + 1;
}

int orient2dExact(Vec2 a, Vec2 b, Vec2 c)
{
    // (a - c) x (b - c) == (b - a) x (c - a).
    double acx, acxt, acy, acyt, bcx, bcxt, bcy, bcyt;
    twoDiff(a.x, c.x, acx, acxt);
    twoDiff(a.y, c.y, acy, acyt);
    twoDiff(b.x, c.x, bcx, bcxt);
    twoDiff(b.y, c.y, bcy, bcyt);

    const double lhs[2] = {acx, acxt}, lhs2[2] = {bcy, bcyt};
    const double rhs[2] = {acy, acyt}, rhs2[2] = {bcx, bcxt};
    double e[17];
    int n = 0;
    for (double u : lhs)
        for (double v : lhs2) {
            double x, y;
            twoProduct(u, v, x, y);
            n = growExpansion(e, n, y);
            n = growExpansion(e, n, x);
        }
    for (double u : rhs)
        for (double v : rhs2) {
            double x, y;
            twoProduct(u, v, x, y);
            n = growExpansion(e, n, -y);
            n = growExpansion(e, n, -x);
        }
    // The expansion is nonoverlapping with increasing magnitude: the sign of
    // the sum is the sign of its most significant nonzero component.
    for (int i = n - 1; i >= 0; --i) {
        if (e[i] > 0.0)
            return 1;
        if (e[i] < 0.0)
            return -1;
    }
    return 0;
}

} // namespace

int orient2d(Vec2 a, Vec2 b, Vec2 c)
{
    const double detLeft = (a.x - c.x) * (b.y - c.y);
    const double detRight = (a.y - c.y) * (b.x - c.x);
    const double det = detLeft - detRight;
    // Shewchuk's ccwerrboundA = (3 + 16 eps) eps, eps = 2^-53.
    constexpr double kEps = 1.1102230246251565e-16;
    constexpr double kErrBound = (3.0 + 16.0 * kEps) * kEps;
    const double bound = kErrBound * (std::fabs(detLeft) + std::fabs(detRight));
    if (det > bound)
        return 1;
    if (-det > bound)
        return -1;
    if (detLeft == 0.0 && detRight == 0.0)
        return 0;
    return orient2dExact(a, b, c);
}

int perturbedSide(Vec2 p, Vec2 q, Vec2 c)
{
    const int s = orient2d(p, q, c);
    if (s != 0)
        return s;
    // orient(p', q', c) = O - dx*delta^2 + dy*delta with O == 0.
    const double dy = q.y - p.y;
    if (dy != 0.0)
        return dy > 0.0 ? 1 : -1;
    return q.x > p.x ? -1 : 1;
}

} // namespace ts
