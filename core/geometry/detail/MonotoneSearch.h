#pragma once

// Private helpers of core/geometry: exact integer searches driven by a
// floating-point guess. Not part of the public API.

#include <cmath>

namespace ts::detail {

/// Clamps a double (possibly huge or non-finite) to [lo, hi] and converts it to int.
inline int clampToInt(double v, int lo, int hi)
{
    if (!(v > lo)) // also catches NaN
        return lo;
    if (v >= hi)
        return hi;
    return static_cast<int>(v);
}

/// The smallest k in [lo, hi] with pred(k) true, or hi + 1 when there is none.
/// pred must be monotone (false ... false true ... true) on [lo, hi]. `guess` is
/// a floating-point estimate of the answer: the search walks a few steps from
/// it, then falls back to bisection, so a poor guess costs O(log n), a good
/// one O(1).
template <class Pred>
int firstTrue(int lo, int hi, double guess, Pred pred)
{
    if (lo > hi)
        return hi + 1;
    int k = clampToInt(std::ceil(guess), lo, hi);
    // Walk: at most a few steps in either direction.
    for (int step = 0; step < 4; ++step) {
        const bool here = pred(k);
        if (here) {
            if (k == lo || !pred(k - 1))
                return k;
            --k;
        } else {
            if (k == hi)
                return hi + 1;
            if (pred(k + 1))
                return k + 1;
            ++k;
        }
    }
    // Bisection on the whole range.
    int a = lo, b = hi + 1; // invariant: pred false below a, true from b
    while (a < b) {
        const int m = a + (b - a) / 2;
        if (pred(m))
            b = m;
        else
            a = m + 1;
    }
    return a;
}

} // namespace ts::detail
