// lib/tests/test_planar_support.hpp — helpers of the planar unit tests: exact (ExactFloat)
// references written independently of the library's predicates (the normative rule of
// context.md transcribed literally, multiplied through by |M|), test polygons (square, L, star,
// 144-vertex comb), and their placement in planes of every dominant axis.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rayproof/config.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/plane/intersect.hpp>
#include <rayproof/polygon/intersect.hpp>
#include <rayproof/polyhedron/intersect.hpp>

#include "test_support.hpp"

namespace rayproof_test {

using rayproof::Edges;
using rayproof::Faces;
using rayproof::Plane;
using rayproof::Polygon;
using rayproof::Polyhedron;
using X = rayproof::detail::ExactFloat;

/// A copy whose float components are materialised (RAYPROOF_FP_BARRIER): rays built from doubles
/// in a test and read back as doubles by an inlined reference can otherwise lose their rounding
/// to float under GCC 12 -O2 SLP vectorisation (config.hpp), and the reference would judge
/// different inputs than the library received.
template <class T>
Ray<T> kept(const Ray<T>& in)
{
    Ray<T> r = in;
    for (int i = 0; i < 3; ++i) {
        RAYPROOF_FP_BARRIER(r.origin[i]);
        RAYPROOF_FP_BARRIER(r.direction[i]);
    }
    RAYPROOF_FP_BARRIER(r.t_min);
    RAYPROOF_FP_BARRIER(r.t_max);
    return r;
}

template <class T>
Plane<T> kept(const Plane<T>& in)
{
    Plane<T> p = in;
    for (int i = 0; i < 3; ++i) RAYPROOF_FP_BARRIER(p.normal[i]);
    RAYPROOF_FP_BARRIER(p.d);
    return p;
}

/// Exact ray–plane terms N = -(D + n·e), M = n·d (inputs finite).
struct ExactRayPlane {
    X num, den;
    int side = 0; // sign(M)
    X e[3], d[3];

    template <class T>
    ExactRayPlane(const Ray<T>& r_in, const Plane<T>& p_in)
    {
        const Ray<T> r = kept(r_in);
        const Plane<T> p = kept(p_in);
        num = X(double(p.d));
        for (int i = 0; i < 3; ++i) {
            e[i] = X(double(r.origin[i]));
            d[i] = X(double(r.direction[i]));
            den = den + X(double(p.normal[i])) * d[i];
            num = num + X(double(p.normal[i])) * e[i];
        }
        num = -num;
        side = den.sign();
    }
    /// |M|·q_i·sign... : Q_i = M e_i + N d_i = M·q_i (q the exact hit point).
    X q_times_m(int i) const { return den * e[i] + num * d[i]; }
};

template <class T>
bool all_finite(const Ray<T>& r)
{
    for (int i = 0; i < 3; ++i)
        if (!finite(r.origin[i]) || !finite(r.direction[i])) return false;
    return true;
}

/// The exact plane decision (reference): valid inputs, M != 0, face wanted, N/M in (t_min, t_max]
/// with the infinite bounds clamped to the largest finite T.
template <class T>
bool reference_plane_hit(const Ray<T>& r_in, const Plane<T>& p_in, Faces faces = Faces::both)
{
    const Ray<T> r = kept(r_in);
    const Plane<T> p = kept(p_in);
    if (!all_finite(r) || !(r.t_min < r.t_max)) return false;
    if (r.direction == Vec3<T>(0, 0, 0)) return false;
    if (!finite(p.d) || !finite(p.normal.x) || !finite(p.normal.y) || !finite(p.normal.z)) return false;
    if (p.normal == Vec3<T>(0, 0, 0)) return false;
    const ExactRayPlane k(r, p);
    if (k.side == 0 || (faces == Faces::front && k.side > 0)) return false;
    const T big = std::numeric_limits<T>::max();
    const X lo(double(std::max(r.t_min, -big))), hi(double(std::min(r.t_max, big)));
    // t > lo  <=>  (N - lo M)/M > 0 ;  t <= hi  <=>  (hi M - N)/M >= 0
    return (k.num - lo * k.den).sign() * k.side > 0 && (hi * k.den - k.num).sign() * k.side >= 0;
}

/// Whether the exact N/M lies in [t - err, t + err].
template <class T>
bool encloses_plane_t(const Ray<T>& r, const Plane<T>& p, T t, T err)
{
    if (!finite(t) || !finite(err)) return false;
    const ExactRayPlane k(r, p);
    if (k.side == 0) return false;
    const X lo = X(double(t)) - X(double(err)), hi = X(double(t)) + X(double(err));
    return (k.num - lo * k.den).sign() * k.side >= 0 && (hi * k.den - k.num).sign() * k.side >= 0;
}

/// Exact sign of a·b.
template <class T>
int exact_dot_sign(const Vec3<T>& a, const Vec3<T>& b)
{
    X s;
    for (int i = 0; i < 3; ++i) s = s + X(double(a[i])) * X(double(b[i]));
    return s.sign();
}

/// The dominant axis of context.md: largest |n_k|, ties to the lowest index.
template <class T>
int dominant_axis(const Vec3<T>& n)
{
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(n[i]) > std::fabs(n[k])) k = i;
    return k;
}

/// The normative crossing rule for the exact hit point (reference): with q = Q/M, each
/// inequality of context.md multiplied by |M| (= M·side):
///   (1) a.y > q.y  <=>  side·(M a.y - Q.y) > 0;
///   (2) s(q.x - a.x)(b.y - a.y) < s(q.y - a.y)(b.x - a.x)
///       <=>  s·side·(Q.x - M a.x)(b.y - a.y) < s·side·(Q.y - M a.y)(b.x - a.x).
/// With Edges::closed also true when q lies on an edge segment (a, b): orient(a, b, q) = 0, i.e.
/// (b.x - a.x)(Q.y - M a.y) - (b.y - a.y)(Q.x - M a.x) = 0, and min(a, b) <= q <= max(a, b) per
/// coordinate, with sign(v - q) = side·sign(M v - Q).
template <class T>
bool reference_inside(const Ray<T>& r, const Polygon<T>& poly, rayproof::Edges edges = rayproof::Edges::half_open)
{
    const ExactRayPlane k(r, poly.plane);
    const int kk = dominant_axis(kept(poly.plane).normal);
    const int ix = kk == 0 ? 1 : 0, iy = kk == 2 ? 1 : 2;
    const X qx = k.q_times_m(ix), qy = k.q_times_m(iy);
    const std::size_t n = poly.vertices.size();
    if (edges == rayproof::Edges::closed) {
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3<T>& a = poly.vertices[i];
            const Vec3<T>& b = poly.vertices[(i + 1) % n];
            const X ax{static_cast<double>(a[ix])}, ay{static_cast<double>(a[iy])};
            const X bx{static_cast<double>(b[ix])}, by{static_cast<double>(b[iy])};
            const int pax = (k.den * ax - qx).sign() * k.side, pbx = (k.den * bx - qx).sign() * k.side;
            const int pay = (k.den * ay - qy).sign() * k.side, pby = (k.den * by - qy).sign() * k.side;
            const bool in_extent = pax * pbx <= 0 && pay * pby <= 0; // min <= q <= max per axis
            const X orient_m = (bx - ax) * (qy - k.den * ay) - (by - ay) * (qx - k.den * ax);
            if (in_extent && orient_m.sign() == 0) return true;
        }
    }
    bool inside = false;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<T>& a = poly.vertices[i];
        const Vec3<T>& b = poly.vertices[(i + 1) % n];
        const X ax{static_cast<double>(a[ix])}, ay{static_cast<double>(a[iy])};
        const X bx{static_cast<double>(b[ix])}, by{static_cast<double>(b[iy])};
        const bool a_above = (k.den * ay - qy).sign() * k.side > 0;
        const bool b_above = (k.den * by - qy).sign() * k.side > 0;
        if (a_above == b_above) continue;
        const int s = (by - ay).sign() * k.side;
        const X lhs = (qx - k.den * ax) * (by - ay), rhs = (qy - k.den * ay) * (bx - ax);
        if (s * (lhs - rhs).sign() < 0) inside = !inside;
    }
    return inside;
}

template <class T>
bool reference_polygon_valid(const Polygon<T>& p)
{
    if (p.vertices.size() < 3) return false;
    for (const Vec3<T>& v : p.vertices)
        for (int i = 0; i < 3; ++i)
            if (!finite(v[i])) return false;
    return true;
}

/// The exact polygon decision (reference).
template <class T>
bool reference_polygon_hit(const Ray<T>& r, const Polygon<T>& p, Faces faces = Faces::both,
                           rayproof::Edges edges = rayproof::Edges::half_open)
{
    return reference_polygon_valid(p) && reference_plane_hit(r, p.plane, faces) && reference_inside(r, p, edges);
}

/// Exact sign of t_a - t_b for the ray against two planes (both hit).
template <class T>
int reference_compare_t(const Ray<T>& r, const Plane<T>& a, const Plane<T>& b)
{
    const ExactRayPlane ka(r, a), kb(r, b);
    return (ka.num * kb.den - kb.num * ka.den).sign() * ka.side * kb.side;
}

// ---- test polygons (2D, in order) --------------------------------------------------------------

using P2 = std::pair<double, double>;

inline std::vector<P2> square2(double x0, double y0, double x1, double y1)
{
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// An L: [0,4]x[0,1] plus [0,1]x[0,4].
inline std::vector<P2> ell2() { return {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}; }

/// A five-pointed star (10 vertices, concave), outer radius 4, inner radius 1.5, centre (0, 0).
inline std::vector<P2> star2()
{
    std::vector<P2> v;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < 10; ++i) {
        const double r = i % 2 == 0 ? 4.0 : 1.5, a = pi / 2 + i * pi / 5;
        v.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return v;
}

/// A comb with `teeth` teeth: base [0, 2 teeth - 1] x [0, 1], tooth i = [2i, 2i+1] x [1, 5];
/// 4·teeth vertices (36 teeth: 144, the size of real NFF faces), concave.
inline std::vector<P2> comb2(int teeth)
{
    std::vector<P2> v{{0, 0}, {2.0 * teeth - 1, 0}};
    for (int i = teeth - 1; i >= 0; --i) {
        v.push_back({2.0 * i + 1, 5});
        v.push_back({2.0 * i, 5});
        if (i > 0) {
            v.push_back({2.0 * i, 1});
            v.push_back({2.0 * i - 1, 1});
        }
    }
    return v;
}

/// Embeds 2D points in 3D with dominant axis k: the 2D (x, y) go to the two other axes in
/// increasing order, the k coordinate is c + alpha x + beta y (|alpha|, |beta| < 1 keeps k
/// dominant), all rounded to T.
template <class T>
std::vector<Vec3<T>> embed(const std::vector<P2>& pts, int k, double c, double alpha = 0, double beta = 0)
{
    const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
    std::vector<Vec3<T>> out;
    for (const P2& p : pts) {
        Vec3<double> v(0);
        v[ix] = p.first;
        v[iy] = p.second;
        v[k] = c + alpha * p.first + beta * p.second;
        out.push_back(Vec3<T>(T(v.x), T(v.y), T(v.z)));
    }
    return out;
}

/// The 3D point with projection (x, y) for dominant axis k and k-coordinate z.
template <class T>
Vec3<T> point3(int k, double x, double y, double z)
{
    const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
    Vec3<double> v(0);
    v[ix] = x;
    v[iy] = y;
    v[k] = z;
    return Vec3<T>(T(v.x), T(v.y), T(v.z));
}

/// Unit vector along axis k times s.
template <class T>
Vec3<T> axis(int k, double s = 1)
{
    Vec3<T> v(0);
    v[k] = T(s);
    return v;
}

template <class T>
std::string describe(const Ray<T>& r)
{
    char buf[120];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a", double(r.t_min), double(r.t_max));
    return "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf;
}

template <class T>
std::string describe(const Plane<T>& p)
{
    char buf[60];
    std::snprintf(buf, sizeof buf, " d=%a", double(p.d));
    return "normal=" + str(p.normal) + buf;
}

} // namespace rayproof_test
