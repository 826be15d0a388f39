// lib/tests/test_quadric_support.hpp — shared helpers of the quadric tests: the list of methods,
// an independent exact (ExactFloat) reference for the ray equation of every quadric shape, its
// roots in long double, ULP distances and case generators.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include <rayproof/config.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/quadric/intersect.hpp>

#include "test_support.hpp"

namespace rayproof_quadric_test {

using rayproof::Cone;
using rayproof::Cylinder;
using rayproof::Ellipsoid;
using rayproof::Hit;
using rayproof::Quadric;
using rayproof::QuadricRoots;
using rayproof::Ray;
using rayproof::Vec3;
using rayproof_test::Rng;
using rayproof_test::test_seed;
using rayproof_test::v3;
using X = rayproof::detail::ExactFloat;

/// static_cast<T>(x) materialised (RAYPROOF_FP_BARRIER): GCC 12's SLP vectoriser at -O2 drops
/// double(float(x)) round trips (config.hpp), so a case generated in double, narrowed to float and
/// read back as double by an inlined reference could otherwise reach the reference unrounded —
/// judging other inputs than the library received.
template <class T>
T narrowed(double x)
{
    T r = static_cast<T>(x);
    RAYPROOF_FP_BARRIER(r);
    return r;
}

/// Calls f(method) for every quadric method.
template <class F>
void for_each_quadric_method(F&& f)
{
    namespace m = rayproof::quadric_method;
    f(m::naive);
    f(m::press);
    f(m::geometric);
}

inline X xabs(const X& x) { return x.sign() < 0 ? -x : x; }

struct XV {
    X x, y, z;
};
template <class T>
XV xv(const Vec3<T>& v)
{
    return XV{X(double(v.x)), X(double(v.y)), X(double(v.z))};
}
inline XV operator-(const XV& a, const XV& b) { return XV{a.x - b.x, a.y - b.y, a.z - b.z}; }
inline X xdot(const XV& a, const XV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Exact coefficients of a positive multiple of the shape's defining function along the ray,
/// f(e + t d) ∝ a t² + 2 b t + c, from the stored values only (written independently of the
/// library: divisions are cleared by multiplying through).
struct XQuadratic {
    X a, b, c;
};

/// General quadric: a = dᵀQd, b = dᵀ(Qe + b), c = f(e).
template <class T>
XQuadratic exact_coefficients(const Ray<T>& r, const Quadric<T>& q)
{
    const X qxx(double(q.qxx)), qyy(double(q.qyy)), qzz(double(q.qzz)), qxy(double(q.qxy)), qxz(double(q.qxz)),
        qyz(double(q.qyz));
    const auto apply = [&](const XV& v) {
        return XV{qxx * v.x + qxy * v.y + qxz * v.z, qxy * v.x + qyy * v.y + qyz * v.z, qxz * v.x + qyz * v.y + qzz * v.z};
    };
    const XV d = xv(r.direction), e = xv(r.origin), b = xv(q.b);
    const XV qd = apply(d), qe = apply(e);
    const XV g{qe.x + b.x, qe.y + b.y, qe.z + b.z};
    const X two(2.0);
    return {xdot(d, qd), xdot(d, g), xdot(e, qe) + two * xdot(b, e) + X(double(q.c))};
}

/// Axial shape with exact a, rb, dr: aa²·f = aa (aa |w|² - (w·a)²) - (rb aa + (w·a) dr)².
inline XQuadratic exact_axial(const XV& d, const XV& w, const XV& a, const X& rb, const X& dr)
{
    const X aa = xdot(a, a), dd = xdot(d, d), dw = xdot(d, w), ww = xdot(w, w), da = xdot(d, a), wa = xdot(w, a);
    const X r0 = rb * aa + wa * dr; // aa·r(s) at the origin
    const X rd = da * dr;           // aa·dr(s)/dt
    return {aa * (aa * dd - da * da) - rd * rd, aa * (aa * dw - da * wa) - rd * r0, aa * (aa * ww - wa * wa) - r0 * r0};
}

template <class T>
XQuadratic exact_coefficients(const Ray<T>& r, const Cylinder<T>& c)
{
    return exact_axial(xv(r.direction), xv(r.origin) - xv(c.base), xv(c.axis), X(double(c.radius)), X());
}

template <class T>
XQuadratic exact_coefficients(const Ray<T>& r, const Cone<T>& c)
{
    return exact_axial(xv(r.direction), xv(r.origin) - xv(c.base), xv(c.apex) - xv(c.base), X(double(c.base_radius)),
                       X(double(c.apex_radius)) - X(double(c.base_radius)));
}

/// Ellipsoid: (rx ry rz)²·f = Σ m_i (w_i + t d_i)² - (rx ry rz)², m_x = ry² rz² etc.
template <class T>
XQuadratic exact_coefficients(const Ray<T>& r, const Ellipsoid<T>& el)
{
    const XV d = xv(r.direction), w = xv(r.origin) - xv(el.center);
    const X rx2 = X(double(el.radii.x)) * X(double(el.radii.x)), ry2 = X(double(el.radii.y)) * X(double(el.radii.y)),
            rz2 = X(double(el.radii.z)) * X(double(el.radii.z));
    const X mx = ry2 * rz2, my = rx2 * rz2, mz = rx2 * ry2;
    return {mx * d.x * d.x + my * d.y * d.y + mz * d.z * d.z, mx * d.x * w.x + my * d.y * w.y + mz * d.z * w.z,
            mx * w.x * w.x + my * w.y * w.y + mz * w.z * w.z - rx2 * ry2 * rz2};
}

/// Reference roots: the real-root count decided exactly (signs of the exact a, b and
/// discriminant), the values from the exact coefficients rounded to long double (relative error
/// <= 3 u_ld each) by the stable Press form: within a few long-double ULP of the exact roots.
struct RefRoots {
    int count = 0; // 0, 1 (linear), 2
    long double t0 = 0, t1 = 0;
    int disc_sign = 0;
};

inline long double to_ld(const X& x)
{
    long double err = 0;
    return x.to<long double>(err);
}

inline RefRoots reference_roots(const XQuadratic& k)
{
    RefRoots r;
    if (k.a.sign() == 0) {
        if (k.b.sign() == 0) return r;
        r.count = 1;
        r.t0 = r.t1 = -to_ld(k.c) / (2 * to_ld(k.b));
        return r;
    }
    const X disc = k.b * k.b - k.a * k.c;
    r.disc_sign = disc.sign();
    if (r.disc_sign < 0) return r;
    const long double a = to_ld(k.a), b = to_ld(k.b), c = to_ld(k.c), dsc = to_ld(disc);
    const long double q = -(b + std::copysign(std::sqrt(dsc), b));
    long double t0 = q == 0 ? 0.0L : q / a, t1 = q == 0 ? 0.0L : c / q;
    if (t1 < t0) std::swap(t0, t1);
    r.count = 2;
    r.t0 = t0;
    r.t1 = t1;
    return r;
}

template <class T, class Shape>
RefRoots reference_roots(const Ray<T>& r, const Shape& s)
{
    return reference_roots(exact_coefficients(r, s));
}

/// Distance in units in the last place of T between x and y (both finite T): the number of
/// representable values between them.
template <class T>
std::uint64_t ulp_distance(T x, T y)
{
    using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
    const auto key = [](T v) {
        Bits b;
        std::memcpy(&b, &v, sizeof b);
        // Map to a monotone integer line (negative values mirrored).
        return b < 0 ? static_cast<std::int64_t>(std::numeric_limits<Bits>::min()) - static_cast<std::int64_t>(b)
                     : static_cast<std::int64_t>(b);
    };
    if (!(std::abs(x) <= std::numeric_limits<T>::max()) || !(std::abs(y) <= std::numeric_limits<T>::max()))
        return std::numeric_limits<std::uint64_t>::max();
    // The difference of two keys can exceed INT64_MAX (opposite signs): subtract modulo 2^64, where
    // the true distance (< 2^64) comes out exactly.
    const std::int64_t a = key(x), b = key(y);
    const auto ua = static_cast<std::uint64_t>(a), ub = static_cast<std::uint64_t>(b);
    return a > b ? ua - ub : ub - ua;
}

/// ULP distance between a computed root and the long-double reference rounded to T.
template <class T>
std::uint64_t root_error_ulp(T computed, long double reference)
{
    return ulp_distance(computed, static_cast<T>(reference));
}

template <class T>
std::string str(const Vec3<T>& v)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "(%a, %a, %a)", double(v.x), double(v.y), double(v.z));
    return buf;
}

template <class T>
std::string describe(const Ray<T>& r)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a", double(r.t_min), double(r.t_max));
    return "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf;
}

template <class T>
std::string describe(const Cylinder<T>& c)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, " radius=%a finite=%d", double(c.radius), int(c.finite));
    return "cylinder base=" + str(c.base) + " axis=" + str(c.axis) + buf;
}

template <class T>
std::string describe(const Cone<T>& c)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, " rb=%a ra=%a", double(c.base_radius), double(c.apex_radius));
    return "cone base=" + str(c.base) + " apex=" + str(c.apex) + buf;
}

template <class T>
std::string describe(const Ellipsoid<T>& e)
{
    return "ellipsoid center=" + str(e.center) + " radii=" + str(e.radii);
}

template <class T>
std::string describe(const Quadric<T>& q)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "quadric Q=(%a %a %a | %a %a %a) c=%a b=", double(q.qxx), double(q.qyy), double(q.qzz),
                  double(q.qxy), double(q.qxz), double(q.qyz), double(q.c));
    return buf + str(q.b);
}

/// A unit vector perpendicular to u (unit).
inline Vec3<double> perpendicular(const Vec3<double>& u, Rng& rng)
{
    for (;;) {
        const Vec3<double> p = glm::cross(u, rng.unit_vector());
        const double l = glm::length(p);
        if (l > 1e-3) return p / l;
    }
}

} // namespace rayproof_quadric_test
