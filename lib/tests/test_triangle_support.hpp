// lib/tests/test_triangle_support.hpp — shared helpers of the triangle, box and mesh tests: an
// independent exact (ExactFloat) reference for ray–triangle and ray–box queries, case
// generators, and the list of triangle methods.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rayproof/box/intersect.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/mesh/intersect.hpp>
#include <rayproof/triangle/intersect.hpp>

#include "test_support.hpp"

namespace rayproof_tri_test {

using rayproof::Box;
using rayproof::Hit;
using rayproof::Ray;
using rayproof::Triangle;
using rayproof::TriangleMesh;
using rayproof::Vec3;
using rayproof::widen;
using rayproof_test::Rng;
using X = rayproof::detail::ExactFloat;

/// Calls f(method) for every triangle method.
template <class F>
void for_each_triangle_method(F&& f)
{
    namespace m = rayproof::triangle_method;
    f(m::moller_trumbore);
    f(m::watertight);
    f(m::certified);
}

inline X xabs(const X& x) { return x.sign() < 0 ? -x : x; }

struct XV {
    X x, y, z;
};
inline XV xv(const Vec3<double>& v) { return XV{X(v.x), X(v.y), X(v.z)}; }
inline XV operator-(const XV& a, const XV& b) { return XV{a.x - b.x, a.y - b.y, a.z - b.z}; }
inline XV xcross(const XV& a, const XV& b)
{
    return XV{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline X xdot(const XV& a, const XV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// The exact ray–triangle reference, written independently of the library: the triple products
/// w_i = d·(p_j × p_k) of the vertex vectors p_i = v_i - e (no edge vectors), M = d·n,
/// N = (v0 - e)·n, n = (v1 - v0) × (v2 - v0). Inputs must be finite.
struct ExactTriangle {
    X w[3], m, num;
    int sign_w[3] = {0, 0, 0};
    bool line_hits = false; // the line meets the closed triangle (not edge-on, not degenerate)

    template <class T>
    ExactTriangle(const Ray<T>& r, const Triangle<T>& tri)
    {
        const XV e = xv(widen<double>(r.origin)), d = xv(widen<double>(r.direction));
        const XV p0 = xv(widen<double>(tri.v0)) - e, p1 = xv(widen<double>(tri.v1)) - e,
                 p2 = xv(widen<double>(tri.v2)) - e;
        w[0] = xdot(d, xcross(p1, p2));
        w[1] = xdot(d, xcross(p2, p0));
        w[2] = xdot(d, xcross(p0, p1));
        const XV n = xcross(xv(widen<double>(tri.v1)) - xv(widen<double>(tri.v0)),
                            xv(widen<double>(tri.v2)) - xv(widen<double>(tri.v0)));
        m = xdot(d, n);
        num = xdot(p0, n);
        bool pos = false, neg = false;
        for (int i = 0; i < 3; ++i) {
            sign_w[i] = w[i].sign();
            pos = pos || sign_w[i] > 0;
            neg = neg || sign_w[i] < 0;
        }
        line_hits = !(pos && neg) && m.sign() != 0;
    }

    /// sign(t - y) for the exact t = N/M (line_hits required).
    int compare_t(double y) const { return (num - X(y) * m).sign() * m.sign(); }

    template <class T>
    bool hit(const Ray<T>& r) const
    {
        if (!line_hits) return false;
        const T big = std::numeric_limits<T>::max();
        const double t_min = double(r.t_min < -big ? -big : r.t_min);
        const double t_max = double(r.t_max > big ? big : r.t_max);
        return compare_t(t_min) > 0 && compare_t(t_max) <= 0;
    }

    /// |t - N/M| <= err exactly.
    bool encloses(double t, double err) const
    {
        if (!(err >= 0)) return false; // NaN or negative: no bound
        if (std::isinf(err)) return true;
        return (xabs(X(err) * m) - xabs(X(t) * m - num)).sign() >= 0;
    }

    double t_approx() const { return ratio(num, m); }

    /// a/b rounded via long double (no overflow for ratios of these polynomials).
    static double ratio(const X& a, const X& b)
    {
        long double ea, eb;
        return double(a.to<long double>(ea) / b.to<long double>(eb));
    }
};

template <class T>
bool valid_inputs(const Ray<T>& r, const Triangle<T>& tri)
{
    return rayproof::is_valid(r) && rayproof::is_valid(tri);
}

template <class T>
std::string str(const Vec3<T>& v)
{
    return rayproof_test::str(v);
}

template <class T>
std::string describe(const Ray<T>& r, const Triangle<T>& tri)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a", double(r.t_min), double(r.t_max));
    return "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf + " v0=" + str(tri.v0) +
           " v1=" + str(tri.v1) + " v2=" + str(tri.v2);
}

template <class T>
Vec3<T> to_t(const Vec3<double>& v)
{
    return Vec3<T>(static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z));
}

/// A random ray–triangle case from one of several families: generic; aimed at a point within a
/// relative offset 10^-k of an edge (either side); through a vertex or an edge point exactly
/// (dyadic coordinates, so the direction is exact); small-integer grid (exact ties: edges,
/// vertices, edge-on, degenerate, t on t_min/t_max); far tiny triangles; interval ends near t.
template <class T>
std::pair<Ray<T>, Triangle<T>> random_triangle_case(Rng& rng)
{
    const T inf = std::numeric_limits<T>::infinity();
    const int family = static_cast<int>(rng.below(6));
    if (family == 3) { // small-integer grid
        const auto i = [&](int lo, int hi) { return T(rng.integer(lo, hi)); };
        Vec3<T> d;
        do d = Vec3<T>(i(-2, 2), i(-2, 2), i(-2, 2)); while (d == Vec3<T>(0, 0, 0));
        const T t_min = i(-3, 2);
        const T t_max = rng.coin() ? inf : t_min + i(1, 6);
        const auto p = [&] { return Vec3<T>(i(-3, 3), i(-3, 3), i(-3, 3)); };
        return {Ray<T>{Vec3<T>(i(-4, 4), i(-4, 4), i(-4, 4)), d, t_min, t_max}, Triangle<T>{p(), p(), p()}};
    }
    if (family == 2) { // exactly through a vertex or an edge point (dyadic data)
        const auto q = [&] { return T(rng.integer(-64, 64)) / T(16); };
        const Triangle<T> tri{Vec3<T>(q(), q(), q()), Vec3<T>(q(), q(), q()), Vec3<T>(q(), q(), q())};
        const Vec3<T> vs[3] = {tri.v0, tri.v1, tri.v2};
        const int a = rng.integer(0, 2), b = (a + 1) % 3;
        const T s = rng.coin() ? T(0) : T(rng.integer(0, 8)) / T(8);
        const Vec3<T> target = vs[a] + s * (vs[b] - vs[a]); // exact: few bits
        const Vec3<T> off(T(rng.integer(-16, 16)), T(rng.integer(-16, 16)), T(rng.integer(-16, 16)));
        const Vec3<T> o = target + off;
        return {Ray<T>{o, target - o, T(0), inf}, tri};
    }
    const double scale = family == 4 ? std::pow(10.0, rng.uniform(-3, 0)) : std::pow(10.0, rng.uniform(-1, 1));
    const Vec3<double> c = rng.in_ball(family == 4 ? 1 : 10);
    const Vec3<double> v0 = c + rng.in_ball(scale), v1 = c + rng.in_ball(scale), v2 = c + rng.in_ball(scale);
    const Triangle<T> tri{to_t<T>(v0), to_t<T>(v1), to_t<T>(v2)};
    const Vec3<double> w0 = widen<double>(tri.v0), w1 = widen<double>(tri.v1), w2 = widen<double>(tri.v2);
    Vec3<double> target;
    if (family == 1 || family == 5) { // near an edge
        const Vec3<double> a = rng.coin() ? w0 : w1, b = rng.coin() ? w2 : (rng.coin() ? w1 : w0);
        const double s = rng.uniform();
        const Vec3<double> inward = (w0 + w1 + w2) / 3.0 - (a + s * (b - a));
        target = a + s * (b - a) + (rng.coin() ? 1 : -1) * std::pow(10.0, -rng.uniform(1, 12)) * inward;
    } else {
        const double b1 = rng.uniform(-0.2, 1), b2 = rng.uniform(-0.2, 1);
        target = w0 + b1 * (w1 - w0) + b2 * (w2 - w0);
    }
    const double dist = family == 4 ? std::pow(10.0, rng.uniform(2, 6)) : rng.uniform(1, 50);
    const Vec3<double> o = target + dist * rng.unit_vector();
    const Vec3<double> dir = (target - o) * std::pow(10.0, rng.uniform(-3, 3));
    Ray<T> r{to_t<T>(o), to_t<T>(dir), T(0), inf};
    if (family == 5) { // an interval end within a few ULP of the hit
        const ExactTriangle x(r, tri);
        if (x.line_hits) {
            T t = static_cast<T>(x.t_approx());
            for (int k = rng.integer(-3, 3); k != 0; k += k > 0 ? -1 : 1) t = std::nextafter(t, k > 0 ? inf : -inf);
            if (rng.coin()) r.t_max = t;
            else r.t_min = t;
            if (!(r.t_min < r.t_max)) r.t_min = -inf;
        }
    }
    return {r, tri};
}

/// Exact closed-segment test of the box: whether some t in [t_min, t_max] has lo <= o + t d <= hi
/// (finite ray; infinite box bounds allowed). Rational slab bounds compared by cross
/// multiplication in ExactFloat.
struct Rational {
    X num, den; // den > 0
    int inf = 0; // -1: -inf, +1: +inf, 0: finite num/den
};
inline bool le(const Rational& a, const Rational& b)
{
    if (a.inf < 0 || b.inf > 0) return true;
    if (a.inf > 0 || b.inf < 0) return false;
    return (b.num * a.den - a.num * b.den).sign() >= 0;
}

template <class T>
struct ExactSlabs {
    std::vector<Rational> lower, upper;
    bool empty_axis = false; // a zero-direction axis with the origin outside the slab

    ExactSlabs(const Ray<T>& r, const Box<T>& b)
    {
        const T big = std::numeric_limits<T>::max();
        const double tmin = double(r.t_min < -big ? -big : r.t_min), tmax = double(r.t_max > big ? big : r.t_max);
        lower.push_back({X(tmin), X(1.0), 0});
        upper.push_back({X(tmax), X(1.0), 0});
        for (int i = 0; i < 3; ++i) {
            const double o = double(r.origin[i]), d = double(r.direction[i]);
            const double lo = double(b.lo[i]), hi = double(b.hi[i]);
            if (d == 0) {
                if (!(lo <= o && o <= hi)) empty_axis = true;
                continue;
            }
            const X ad(std::fabs(d));
            const auto bound = [&](double p) -> Rational { // (p - o)/d
                if (std::isinf(p)) return {X(), X(1.0), (p > 0) == (d > 0) ? 1 : -1};
                const X n = d > 0 ? X(p) - X(o) : X(o) - X(p);
                return {n, ad, 0};
            };
            lower.push_back(bound(d > 0 ? lo : hi));
            upper.push_back(bound(d > 0 ? hi : lo));
        }
    }
    bool meets() const
    {
        if (empty_axis) return false;
        for (const auto& l : lower)
            for (const auto& u : upper)
                if (!le(l, u)) return false;
        return true;
    }
    /// The exact entry (max lower over the axes only) and exit (min upper), without t_min/t_max.
    const Rational& entry() const { return max_of(lower, true); }
    const Rational& exit() const { return max_of(upper, false); }

private:
    const Rational& max_of(const std::vector<Rational>& v, bool max) const
    {
        static const Rational minus_inf{X(), X(1.0), -1}, plus_inf{X(), X(1.0), 1};
        const Rational* best = max ? &minus_inf : &plus_inf;
        for (std::size_t k = 1; k < v.size(); ++k) // skip the ray interval (index 0)
            if (max ? !le(v[k], *best) : !le(*best, v[k])) best = &v[k];
        return *best;
    }
};

/// |t - q| <= err for the rational q (finite).
inline bool rational_encloses(const Rational& q, double t, double err)
{
    if (q.inf != 0) return false;
    return (X(err) * q.den - xabs(X(t) * q.den - q.num)).sign() >= 0;
}

template <class T>
std::string describe_box(const Ray<T>& r, const Box<T>& b)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a", double(r.t_min), double(r.t_max));
    return "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf + " lo=" + str(b.lo) + " hi=" + str(b.hi);
}

} // namespace rayproof_tri_test
