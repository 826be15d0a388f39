// lib/tests/test_grid_support.hpp — an independent, slow reference for the normative grid cell
// sequence (docs/acceleration.md, "Regular grid"), written without the library's traversal code:
// every plane crossing strictly inside the segment is an exact rational (ExactFloat numerator and
// denominator); the crossings are sorted, and the cell of each open interval between consecutive
// distinct crossings is read off at the interval's exact midpoint (a point on no plane of a moving
// axis), so no tie rule is needed except for the start point when t0 == t1 and for resting axes.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <rayproof/detail/exact_float.hpp>
#include <rayproof/grid/geometry.hpp>
#include <rayproof/ray.hpp>

namespace rayproof_test {

using X = rayproof::detail::ExactFloat;

/// num/den with den != 0.
struct Rational {
    X num, den;
};

inline int cmp(const Rational& a, const Rational& b)
{
    return (a.num * b.den - b.num * a.den).sign() * a.den.sign() * b.den.sign();
}

/// sign(o + t·d - b) exactly.
inline int position_sign(double o, double d, const Rational& t, double b)
{
    return ((X(o) - X(b)) * t.den + t.num * X(d)).sign() * t.den.sign();
}

using Cell = std::array<std::uint32_t, 3>;

/// The normative sequence by brute force.
template <class T>
std::vector<Cell> reference_cells(const rayproof::GridGeometry<T>& g, const rayproof::Ray<T>& ray)
{
    std::vector<Cell> out;
    if (!rayproof::is_valid(ray) || !rayproof::is_valid(g)) return out;
    const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
    const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
    const T big = std::numeric_limits<T>::max();
    // The segment [t0, t1] inside the closed box; empty flags.
    bool have_lo = ray.t_min >= -big, have_hi = ray.t_max <= big;
    Rational lo{X(double(ray.t_min)), X(1.0)}, hi{X(double(ray.t_max)), X(1.0)};
    for (int a = 0; a < 3; ++a) {
        const std::vector<T>& p = g.planes[std::size_t(a)];
        const double blo = p.front(), bhi = p.back();
        if (d[a] == 0) {
            if (o[a] < blo || o[a] > bhi) return out;
            continue;
        }
        Rational ta{X(blo) - X(o[a]), X(d[a])}, tb{X(bhi) - X(o[a]), X(d[a])};
        if (cmp(ta, tb) > 0) std::swap(ta, tb);
        if (!have_lo || cmp(ta, lo) > 0) lo = ta;
        if (!have_hi || cmp(tb, hi) < 0) hi = tb;
        have_lo = have_hi = true;
    }
    if (cmp(lo, hi) > 0) return out;
    auto cell_at = [&](const Rational& t, bool right_limit_rule) {
        Cell c{};
        for (int a = 0; a < 3; ++a) {
            const std::vector<T>& p = g.planes[std::size_t(a)];
            const std::int64_t n = std::int64_t(p.size()) - 1;
            auto below = [&](std::int64_t j) { // b_j <= the (right-limit) position
                const double b = double(p[std::size_t(j)]);
                const int s = d[a] == 0 ? (o[a] > b ? 1 : (o[a] < b ? -1 : 0)) : position_sign(o[a], d[a], t, b);
                return s > 0 || (s == 0 && (d[a] > 0 || d[a] == 0 || !right_limit_rule));
            };
            std::int64_t k = -1, h = n + 1; // largest k with below(k): below is monotone in k
            while (h - k > 1) {
                const std::int64_t m = k + (h - k) / 2;
                if (below(m)) k = m; else h = m;
            }
            if (k < 0) k = 0;
            if (k >= n) k = n - 1;
            c[std::size_t(a)] = std::uint32_t(k);
        }
        return c;
    };
    if (cmp(lo, hi) == 0) {
        out.push_back(cell_at(lo, true));
        return out;
    }
    // Every crossing strictly inside (lo, hi), sorted, distinct.
    std::vector<Rational> ev{lo};
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) continue;
        for (T b : g.planes[std::size_t(a)]) {
            Rational t{X(double(b)) - X(o[a]), X(d[a])};
            if (cmp(t, lo) > 0 && cmp(t, hi) < 0) ev.push_back(t);
        }
    }
    std::sort(ev.begin() + 1, ev.end(), [](const Rational& x, const Rational& y) { return cmp(x, y) < 0; });
    std::vector<Rational> uniq;
    for (const Rational& r : ev)
        if (uniq.empty() || cmp(uniq.back(), r) != 0) uniq.push_back(r);
    uniq.push_back(hi);
    for (std::size_t i = 0; i + 1 < uniq.size(); ++i) {
        const Rational& a = uniq[i];
        const Rational& b = uniq[i + 1];
        const Rational mid{a.num * b.den + b.num * a.den, X(2.0) * a.den * b.den};
        const Cell c = cell_at(mid, false); // the midpoint lies on no plane of a moving axis
        if (out.empty() || out.back() != c) out.push_back(c);
    }
    return out;
}

} // namespace rayproof_test
