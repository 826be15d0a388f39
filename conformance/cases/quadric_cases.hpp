// conformance/cases/quadric_cases.hpp — the quadric case families of the conformance suite
// (issue 4): general quadrics, cylinders (infinite and finite), NFF truncated cones and
// axis-aligned ellipsoids, with rays aimed where the methods of rayproof/quadric/ fail.
//
// Deterministic for a seed: one random draw per statement (the evaluation order of function
// arguments is unspecified and differs between compilers). Every shape and ray is built in
// double, rounded to T once (pin(): the rounding is pinned by RAYPROOF_FP_BARRIER so GCC's SLP
// vectoriser cannot drop a double(float(x)) round trip), and the geometry that depends on the
// shape (surface points, tangents, the tip) is computed from the rounded shape widened back, so
// the cases are hard for exactly the values a method receives. The oracle judges those values.
// No CGAL here.
//
// Families (n cases each; every family mixes the four shape kinds unless it says otherwise):
//   quadric_random    random shapes, origins within a few sizes, rays aimed at the shape's
//                     neighbourhood; 10 % finite t_max, 5 % negative t_min, 10 % non-unit
//                     directions; about 4 % invalid inputs (NaN, inf, zero direction,
//                     t_min >= t_max, degenerate shapes).
//   quadric_tangent   the exact tangent at a surface point (computed in double), then either the
//                     rounded direction moved by -4..4 ULP per component, or the origin moved
//                     off the tangent line by 10^U(-12,-2) sizes along the normal.
//   quadric_axis      cylinders, cones and axis-symmetric paraboloids: rays along the axis
//                     (exactly the stored axis vector, or its rounded unit), parallel to it at a
//                     radial offset, tilted from it by 10^U(-10,-1), and parallel to a cone's
//                     generator (A = 0 in reals).
//   quadric_far_tiny  shapes of size 10^U(-2,0) seen from distance/size 10^U(0,8) (origins in
//                     [-10,10]^3, so the difference rounds); ratio = distance/size.
//   quadric_surface   origins at a surface point rounded to T, t_min = 0, directions uniform.
//   quadric_general   Quadric only: ellipsoids, hyperboloids of one and two sheets, elliptic
//                     double cones, elliptic and hyperbolic paraboloids, elliptic and hyperbolic
//                     cylinders, planes, and random symmetric Q; rotated in 3 of 4 cases.
//   cone_apex         cones with a tip (apex_radius 0, or small: 10^U(-8,-2)·base_radius; the
//                     tip at the base end in 1 of 5) and rays through or near the tip: from
//                     random directions, along the axis into the tip (from outside and from
//                     inside), along a generator through the tip; offsets 0 (10 %) or
//                     10^U(-12,0) heights. ratio = closest approach of the rounded ray line to
//                     the rounded tip point / height.
//   ellipsoid_aspect  ellipsoids (3 of 4 axis-aligned Ellipsoid, 1 of 4 rotated Quadric) with
//                     aspect ratios up to 10^6 (needles, pancakes), random and near-tangent rays.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

#include <rayproof/config.hpp>
#include <rayproof/quadric/cone.hpp>
#include <rayproof/quadric/cylinder.hpp>
#include <rayproof/quadric/ellipsoid.hpp>
#include <rayproof/quadric/quadric.hpp>
#include <rayproof/ray.hpp>

#include "rng.hpp"

namespace rayproof::cases {

/// The shape of a quadric case; the variant index is the QuadricKind.
template <class T>
using QuadricShape = std::variant<Quadric<T>, Cylinder<T>, Cone<T>, Ellipsoid<T>>;

/// Shape kind of a quadric case (the index of QuadricShape).
enum class QuadricKind : std::uint8_t { quadric, cylinder, cone, ellipsoid };

/// Number of QuadricKind values.
inline constexpr int quadric_kind_count = 4;

/// One ray–quadric test. `ratio` is the family's stability parameter (quadric_far_tiny:
/// distance/size; cone_apex: closest approach to the tip / height); NaN elsewhere.
template <class T>
struct QuadricCase {
    Ray<T> ray;
    QuadricShape<T> shape;
    double ratio = std::numeric_limits<double>::quiet_NaN();
    QuadricKind kind() const noexcept { return static_cast<QuadricKind>(shape.index()); }
};

namespace detail_quadric {

using V = Vec3<double>;
constexpr double two_pi = 6.283185307179586;

/// x rounded to T, the rounding pinned (see the header comment).
template <class T>
T pin(double x)
{
    T v = static_cast<T>(x);
    RAYPROOF_FP_BARRIER(v);
    return v;
}

template <class T>
Vec3<T> pin3(const V& v)
{
    const T x = pin<T>(v.x);
    const T y = pin<T>(v.y);
    const T z = pin<T>(v.z);
    return {x, y, z};
}

template <class T>
V widen(const Vec3<T>& v)
{
    return {double(v.x), double(v.y), double(v.z)};
}

/// Moves x by k representable steps of T (k may be negative).
template <class T>
T step(T x, int k)
{
    for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<T>::infinity());
    for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<T>::infinity());
    return x;
}

/// A unit vector perpendicular to the unit vector a, and the third of the right-handed frame.
inline void frame(const V& a, V& e1, V& e2)
{
    const V helper = std::abs(a.x) < 0.9 ? V(1, 0, 0) : V(0, 1, 0);
    e1 = glm::normalize(glm::cross(a, helper));
    e2 = glm::cross(a, e1);
}

/// A random unit direction; axis-aligned (±x, ±y, ±z exactly) with probability p_aligned.
inline V direction(Rng& rng, double p_aligned)
{
    if (rng.uniform() < p_aligned) {
        const int k = int(rng.below(3));
        V v(0);
        v[k] = rng.coin() ? 1.0 : -1.0;
        return v;
    }
    return rng.unit_vector();
}

/// A random unit vector perpendicular to the unit vector a.
inline V perpendicular(Rng& rng, const V& a)
{
    V e1, e2;
    frame(a, e1, e2);
    const double phi = rng.uniform(0, two_pi);
    return std::cos(phi) * e1 + std::sin(phi) * e2;
}

/// A shape in double (the values of the T shape widened exactly once rounded), with the point
/// and size rays are aimed at.
struct ShapeD {
    QuadricKind kind = QuadricKind::quadric;
    Quadric<double> q;
    Cylinder<double> cyl;
    Cone<double> cone;
    Ellipsoid<double> ell;
    V center{0};
    double size = 1;
    bool axis_symmetric = false; // quadric: a paraboloid/cylinder whose axis is `axis`
    V axis{0, 0, 1};
};

/// f(p) of the general quadric, in double.
inline double qf(const Quadric<double>& q, const V& p)
{
    const V qp = rayproof::detail::quadric_apply(q, p);
    return glm::dot(p, qp) + 2 * glm::dot(q.b, p) + q.c;
}

/// The quadric (p - c0)ᵀM(p - c0) + 2β w·(p - c0) - k, M = R diag(l) Rᵀ, w = R e3, as Quadric.
inline Quadric<double> canonical(const V& c0, const V& r1, const V& r2, const V& r3, const V& l, double beta, double k)
{
    // M = Σ l_i r_i r_iᵀ
    auto m = [&](int i, int j) { return l.x * r1[i] * r1[j] + l.y * r2[i] * r2[j] + l.z * r3[i] * r3[j]; };
    Quadric<double> q;
    q.qxx = m(0, 0);
    q.qyy = m(1, 1);
    q.qzz = m(2, 2);
    q.qxy = m(0, 1);
    q.qxz = m(0, 2);
    q.qyz = m(1, 2);
    const V mc = rayproof::detail::quadric_apply(q, c0);
    q.b = beta * r3 - mc;
    q.c = glm::dot(c0, mc) - 2 * beta * glm::dot(r3, c0) - k;
    return q;
}

/// Quadric types of quadric_general (and of the quadric kind elsewhere).
enum QuadricType { ellipsoid_t, hyperboloid1_t, hyperboloid2_t, cone_t, paraboloid_t, saddle_t, ell_cylinder_t,
                   hyp_cylinder_t, plane_t, generic_t, quadric_type_count };

/// A random general quadric of the given type about `center` with features of size `size`.
inline ShapeD random_quadric(Rng& rng, int type, const V& center, double size, bool rotated)
{
    ShapeD s;
    s.kind = QuadricKind::quadric;
    s.center = center;
    s.size = size;
    V r1(1, 0, 0), r2(0, 1, 0), r3(0, 0, 1);
    if (rotated) {
        r3 = rng.unit_vector();
        frame(r3, r1, r2);
    }
    const double inv2 = 1 / (size * size);
    const double l1 = rng.uniform(0.3, 3) * inv2;
    const double l2 = rng.uniform(0.3, 3) * inv2;
    const double l3 = rng.uniform(0.3, 3) * inv2;
    const double k = rng.uniform(0.3, 3);
    const double beta_sign = rng.coin() ? 1.0 : -1.0;
    const double beta = beta_sign * rng.uniform(0.3, 3) / size;
    s.axis = r3;
    switch (type) {
    case ellipsoid_t: s.q = canonical(center, r1, r2, r3, V(l1, l2, l3), 0, k); break;
    case hyperboloid1_t: s.q = canonical(center, r1, r2, r3, V(l1, l2, -l3), 0, k); break;
    case hyperboloid2_t: s.q = canonical(center, r1, r2, r3, V(l1, l2, -l3), 0, -k); break;
    case cone_t: s.q = canonical(center, r1, r2, r3, V(l1, l2, -l3), 0, 0); break;
    case paraboloid_t:
        s.q = canonical(center, r1, r2, r3, V(l1, l2, 0), beta, 0);
        s.axis_symmetric = true;
        break;
    case saddle_t: s.q = canonical(center, r1, r2, r3, V(l1, -l2, 0), beta, 0); break;
    case ell_cylinder_t:
        s.q = canonical(center, r1, r2, r3, V(l1, l2, 0), 0, k);
        s.axis_symmetric = true;
        break;
    case hyp_cylinder_t: s.q = canonical(center, r1, r2, r3, V(l1, -l2, 0), 0, k); break;
    case plane_t: s.q = canonical(center, r1, r2, r3, V(0, 0, 0), beta, 0); break;
    default: {
        // Random symmetric Q, b = -Q·center + g, c chosen so the surface passes through a point
        // at distance `size` from the centre.
        Quadric<double>& q = s.q;
        q.qxx = rng.uniform(-1, 1) * inv2;
        q.qyy = rng.uniform(-1, 1) * inv2;
        q.qzz = rng.uniform(-1, 1) * inv2;
        q.qxy = rng.uniform(-1, 1) * inv2;
        q.qxz = rng.uniform(-1, 1) * inv2;
        q.qyz = rng.uniform(-1, 1) * inv2;
        const V g = rng.in_ball(1 / size);
        q.b = g - rayproof::detail::quadric_apply(q, center);
        const V u = rng.unit_vector();
        const V p = center + size * u;
        q.c = 0;
        q.c = -qf(q, p);
        break;
    }
    }
    return s;
}

inline ShapeD random_cylinder(Rng& rng, const V& center, double size, double p_aligned)
{
    ShapeD s;
    s.kind = QuadricKind::cylinder;
    const V dir = direction(rng, p_aligned);
    const double len = size * rng.uniform(1, 4);
    s.cyl.radius = size * rng.log_uniform(-0.7, 0);
    s.cyl.finite = rng.coin();
    s.cyl.axis = len * dir;
    s.cyl.base = center - 0.5 * s.cyl.axis;
    s.center = center;
    s.size = std::max(s.cyl.radius, 0.5 * len);
    s.axis = dir;
    return s;
}

/// tip: 0 none (random radii, either may be 0 in 15 %), 1 apex_radius 0, 2 apex_radius small,
/// 3 base_radius 0.
inline ShapeD random_cone(Rng& rng, const V& center, double size, double p_aligned, int tip)
{
    ShapeD s;
    s.kind = QuadricKind::cone;
    const V dir = direction(rng, p_aligned);
    const double h = size * rng.uniform(1, 3);
    double rb = size * rng.uniform(0.1, 1);
    double ra = size * rng.uniform(0.1, 1);
    if (tip == 0) {
        const double z = rng.uniform();
        if (z < 0.15) ra = 0;
        else if (z < 0.3) rb = 0;
    } else if (tip == 1) {
        ra = 0;
    } else if (tip == 2) {
        const double f = rng.log_uniform(-8, -2);
        ra = rb * f;
    } else {
        rb = 0;
    }
    const V a = h * dir;
    s.cone.base = center - 0.5 * a;
    s.cone.apex = center + 0.5 * a;
    s.cone.base_radius = rb;
    s.cone.apex_radius = ra;
    s.center = center;
    s.size = std::max(0.5 * h, std::max(rb, ra));
    s.axis = dir;
    return s;
}

/// Radii size·10^U(-0.7, 0); with `extreme`, one or two radii scaled by 10^U(-6, -2).
inline ShapeD random_ellipsoid(Rng& rng, const V& center, double size, bool extreme)
{
    ShapeD s;
    s.kind = QuadricKind::ellipsoid;
    V r;
    r.x = size * rng.log_uniform(-0.7, 0);
    r.y = size * rng.log_uniform(-0.7, 0);
    r.z = size * rng.log_uniform(-0.7, 0);
    if (extreme) {
        const int k = int(rng.below(3));
        const double f = rng.log_uniform(-6, -2);
        r[k] *= f;
        if (rng.coin()) { // a needle rather than a pancake
            const double g = rng.log_uniform(-6, -2);
            r[(k + 1) % 3] *= g;
        }
    }
    s.ell.center = center;
    s.ell.radii = r;
    s.center = center;
    s.size = std::max(r.x, std::max(r.y, r.z));
    return s;
}

/// A rotated quadric ellipsoid with semi-axes size·(1, f1, f2), f from 10^U(-6, 0).
inline ShapeD extreme_quadric_ellipsoid(Rng& rng, const V& center, double size)
{
    ShapeD s;
    s.kind = QuadricKind::quadric;
    V r3 = rng.unit_vector();
    V r1, r2;
    frame(r3, r1, r2);
    const double f1 = rng.log_uniform(-6, 0);
    const double f2 = rng.log_uniform(-6, 0);
    const double a1 = size, a2 = size * f1, a3 = size * f2;
    s.q = canonical(center, r1, r2, r3, V(1 / (a1 * a1), 1 / (a2 * a2), 1 / (a3 * a3)), 0, 1);
    s.center = center;
    s.size = size;
    return s;
}

/// A random shape of the kind (quadric types drawn uniformly).
inline ShapeD random_shape(Rng& rng, QuadricKind kind, const V& center, double size)
{
    switch (kind) {
    case QuadricKind::quadric: {
        const int type = int(rng.below(quadric_type_count));
        const bool rotated = rng.below(4) != 0;
        return random_quadric(rng, type, center, size, rotated);
    }
    case QuadricKind::cylinder: return random_cylinder(rng, center, size, 0.2);
    case QuadricKind::cone: return random_cone(rng, center, size, 0.2, 0);
    default: return random_ellipsoid(rng, center, size, false);
    }
}

/// Rounds the shape to T and replaces the double values by the rounded ones widened.
template <class T>
QuadricShape<T> round_shape(ShapeD& s)
{
    switch (s.kind) {
    case QuadricKind::quadric: {
        Quadric<T> q;
        q.qxx = pin<T>(s.q.qxx);
        q.qyy = pin<T>(s.q.qyy);
        q.qzz = pin<T>(s.q.qzz);
        q.qxy = pin<T>(s.q.qxy);
        q.qxz = pin<T>(s.q.qxz);
        q.qyz = pin<T>(s.q.qyz);
        q.b = pin3<T>(s.q.b);
        q.c = pin<T>(s.q.c);
        s.q = {double(q.qxx), double(q.qyy), double(q.qzz), double(q.qxy), double(q.qxz), double(q.qyz),
               widen(q.b), double(q.c)};
        return q;
    }
    case QuadricKind::cylinder: {
        Cylinder<T> c;
        c.base = pin3<T>(s.cyl.base);
        c.axis = pin3<T>(s.cyl.axis);
        c.radius = pin<T>(s.cyl.radius);
        c.finite = s.cyl.finite;
        s.cyl = {widen(c.base), widen(c.axis), double(c.radius), c.finite};
        return c;
    }
    case QuadricKind::cone: {
        Cone<T> c;
        c.base = pin3<T>(s.cone.base);
        c.base_radius = pin<T>(s.cone.base_radius);
        c.apex = pin3<T>(s.cone.apex);
        c.apex_radius = pin<T>(s.cone.apex_radius);
        s.cone = {widen(c.base), double(c.base_radius), widen(c.apex), double(c.apex_radius)};
        return c;
    }
    default: {
        Ellipsoid<T> e;
        e.center = pin3<T>(s.ell.center);
        e.radii = pin3<T>(s.ell.radii);
        s.ell = {widen(e.center), widen(e.radii)};
        return e;
    }
    }
}

/// A point on the (double, already rounded) surface and the unit outward normal there.
/// Quadric: a root of a random line through the neighbourhood of the centre (false if none was
/// found in 64 tries).
inline bool surface_point(Rng& rng, const ShapeD& s, V& p, V& n)
{
    switch (s.kind) {
    case QuadricKind::cylinder: {
        const Cylinder<double>& c = s.cyl;
        const V ah = glm::normalize(c.axis);
        const double t = c.finite ? rng.uniform(0, 1) : rng.uniform(-1, 2);
        const V radial = perpendicular(rng, ah);
        p = c.base + t * c.axis + c.radius * radial;
        n = radial;
        return true;
    }
    case QuadricKind::cone: {
        const Cone<double>& c = s.cone;
        const V a = c.apex - c.base;
        const double al = glm::length(a);
        const V ah = a / al;
        const double t = rng.uniform(0, 1);
        const V radial = perpendicular(rng, ah);
        const double rho = c.base_radius + t * (c.apex_radius - c.base_radius);
        p = c.base + t * a + rho * radial;
        n = glm::normalize(al * radial - (c.apex_radius - c.base_radius) * ah);
        return true;
    }
    case QuadricKind::ellipsoid: {
        const Ellipsoid<double>& e = s.ell;
        const V u = rng.unit_vector();
        p = e.center + e.radii * u;
        n = glm::normalize(u / e.radii);
        return true;
    }
    default: {
        const Quadric<double>& q = s.q;
        for (int attempt = 0; attempt < 64; ++attempt) {
            const V o = s.center + rng.in_ball(2 * s.size);
            const V v = rng.unit_vector();
            const V qv = rayproof::detail::quadric_apply(q, v);
            const double A = glm::dot(v, qv);
            const double B = glm::dot(v, rayproof::detail::quadric_apply(q, o) + q.b);
            const double C = qf(q, o);
            double t;
            if (A == 0) {
                if (B == 0) continue;
                t = -C / (2 * B);
            } else {
                const double D = B * B - A * C;
                if (!(D >= 0)) continue;
                const double h = -(B + std::copysign(std::sqrt(D), B));
                const bool near = rng.coin();
                t = h != 0 ? (near ? C / h : h / A) : -B / A;
            }
            if (!std::isfinite(t) || std::abs(t) > 8 * s.size) continue;
            p = o + t * v;
            const V g = rayproof::detail::quadric_apply(q, p) + q.b;
            const double gl = glm::length(g);
            if (!(gl > 0) || !std::isfinite(gl)) continue;
            n = g / gl;
            return true;
        }
        return false;
    }
    }
}

/// A ray from e toward aim (unit direction in double, rounded; 10 % scaled by 10^U(-3, 3) when
/// `scaled`), t in (0, inf).
template <class T>
Ray<T> aimed_ray(Rng& rng, const V& e, const V& aim, bool scaled)
{
    Ray<T> r;
    r.origin = pin3<T>(e);
    V d = glm::normalize(aim - e);
    if (scaled && rng.below(10) == 0) {
        const double f = rng.log_uniform(-3, 3);
        d *= f;
    }
    r.direction = pin3<T>(d);
    return r;
}

/// Aim point: uniform in the ball of 1.5 sizes about the centre.
inline V aim_point(Rng& rng, const ShapeD& s) { return s.center + rng.in_ball(1.5 * s.size); }

/// A random origin at distance size·U(1.5, 6) from the centre.
inline V origin_near(Rng& rng, const ShapeD& s)
{
    const double dist = s.size * rng.uniform(1.5, 6);
    return s.center + dist * rng.unit_vector();
}

template <class T>
QuadricCase<T> make_case(const Ray<T>& ray, const QuadricShape<T>& shape, double ratio = std::numeric_limits<double>::quiet_NaN())
{
    QuadricCase<T> c;
    c.ray = ray;
    c.shape = shape;
    c.ratio = ratio;
    return c;
}

/// Makes the case invalid in one of the ways the contract names (ray or shape).
template <class T>
void make_invalid(Rng& rng, QuadricCase<T>& c)
{
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const T inf = std::numeric_limits<T>::infinity();
    const int axis = int(rng.below(3));
    switch (rng.below(7)) {
    case 0: c.ray.origin[axis] = nan; break;
    case 1: c.ray.direction[axis] = rng.coin() ? inf : -inf; break;
    case 2: c.ray.direction = Vec3<T>(T(0)); break;
    case 3: c.ray.t_max = c.ray.t_min; break;
    case 4: c.ray.t_min = nan; break;
    case 5: c.ray.origin[axis] = inf; break;
    default:
        // A degenerate shape.
        std::visit(
            [&](auto& s) {
                using S = std::decay_t<decltype(s)>;
                const bool neg = rng.coin();
                if constexpr (std::is_same_v<S, Quadric<T>>) {
                    if (neg) s = Quadric<T>{}; // Q = 0, b = 0: constant f
                    else s.c = nan;
                } else if constexpr (std::is_same_v<S, Cylinder<T>>) {
                    if (neg) s.radius = -T(0);
                    else s.axis = Vec3<T>(T(0));
                } else if constexpr (std::is_same_v<S, Cone<T>>) {
                    if (neg) {
                        s.base_radius = T(0);
                        s.apex_radius = T(0);
                    } else {
                        s.apex = s.base;
                    }
                } else {
                    s.radii[axis] = neg ? T(0) : -s.radii[axis];
                }
            },
            c.shape);
    }
}

} // namespace detail_quadric

/// quadric_random (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_random(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 150));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto kind = static_cast<QuadricKind>(rng.below(quadric_kind_count));
        const V center = rng.in_box(-2, 2);
        const double size = rng.log_uniform(-1, 0.3);
        ShapeD s = random_shape(rng, kind, center, size);
        const QuadricShape<T> shape = round_shape<T>(s);
        const V e = origin_near(rng, s);
        const V aim = aim_point(rng, s);
        QuadricCase<T> c = make_case(aimed_ray<T>(rng, e, aim, true), shape);
        const double which = rng.uniform();
        const double dist = glm::length(aim - e);
        if (which < 0.1) {
            const double f = rng.uniform(0.3, 2);
            c.ray.t_max = pin<T>(f * dist);
        } else if (which < 0.15) {
            const double f = rng.uniform(0.1, 3);
            c.ray.t_min = pin<T>(-f * dist);
        }
        if (rng.below(25) == 0) make_invalid(rng, c);
        out.push_back(c);
    }
    return out;
}

/// quadric_tangent (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_tangent(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 151));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    while (out.size() < n) {
        const auto kind = static_cast<QuadricKind>(rng.below(quadric_kind_count));
        const V center = rng.in_box(-2, 2);
        const double size = rng.log_uniform(-1, 0.3);
        ShapeD s = random_shape(rng, kind, center, size);
        const QuadricShape<T> shape = round_shape<T>(s);
        V p, nrm;
        if (!surface_point(rng, s, p, nrm)) continue;
        const V tangent = perpendicular(rng, nrm);
        const double back = s.size * rng.log_uniform(0, 1);
        V e = p - back * tangent;
        const bool offset = rng.coin();
        if (offset) {
            const double delta = rng.log_uniform(-12, -2);
            const double sign = rng.coin() ? 1.0 : -1.0;
            e += sign * delta * s.size * nrm;
        }
        Ray<T> r;
        r.origin = pin3<T>(e);
        r.direction = pin3<T>(tangent);
        if (!offset)
            for (int j = 0; j < 3; ++j) {
                const int k = int(rng.below(9)) - 4;
                r.direction[j] = step(r.direction[j], k);
            }
        out.push_back(make_case(r, shape));
    }
    return out;
}

/// quadric_axis (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_axis(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 152));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const V center = rng.in_box(-2, 2);
        const double size = rng.log_uniform(-1, 0.3);
        const std::uint64_t k = rng.below(3);
        ShapeD s;
        if (k == 0) s = random_cylinder(rng, center, size, 0.4);
        else if (k == 1) s = random_cone(rng, center, size, 0.4, int(rng.below(4)));
        else {
            const int type = rng.coin() ? paraboloid_t : ell_cylinder_t;
            const bool rotated = rng.coin();
            s = random_quadric(rng, type, center, size, rotated);
        }
        const QuadricShape<T> shape = round_shape<T>(s);
        // The axis as the method sees it (cylinder/cone: the stored vector; else the unit).
        V ax = s.axis;
        if (s.kind == QuadricKind::cylinder) ax = s.cyl.axis;
        if (s.kind == QuadricKind::cone) ax = s.cone.apex - s.cone.base;
        const V ah = glm::normalize(ax);
        const double sign = rng.coin() ? 1.0 : -1.0;
        const double along = s.size * rng.uniform(1.5, 6);
        V e = s.center - sign * along * ah;
        const std::uint64_t how = rng.below(5);
        V d = sign * ah;
        if (how == 1 || how == 3) { // radial offset: parallel to the axis, off it
            const double rad = s.size * rng.uniform(0, 1.5);
            e += rad * perpendicular(rng, ah);
        }
        if (how == 2 || how == 3) { // tilted
            const double angle = rng.log_uniform(-10, -1);
            d = glm::normalize(d + angle * perpendicular(rng, ah));
        }
        if (how == 4 && s.kind == QuadricKind::cone) { // parallel to a generator
            const Cone<double>& c = s.cone;
            const V radial = perpendicular(rng, ah);
            const V g0 = c.base + c.base_radius * radial;
            const V g1 = c.apex + c.apex_radius * radial;
            d = glm::normalize(g1 - g0);
            const double off = s.size * rng.uniform(-1.5, 1.5);
            e = c.base + off * radial - along * d;
        }
        Ray<T> r;
        r.origin = pin3<T>(e);
        if (how == 0 && s.kind != QuadricKind::quadric && rng.coin()) {
            // Exactly the stored axis vector (a multiple of it in reals: d⊥ = 0 exactly).
            r.direction = pin3<T>(sign * ax);
        } else {
            r.direction = pin3<T>(d);
        }
        out.push_back(make_case(r, shape));
    }
    return out;
}

/// quadric_far_tiny (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_far_tiny(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 153));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto kind = static_cast<QuadricKind>(rng.below(quadric_kind_count));
        const double ratio = rng.log_uniform(0, 8);
        const double size = rng.log_uniform(-2, 0);
        const V e = rng.in_box(-10, 10);
        // Quadrics keep their features near their coordinate origin (docs: a quadric written far
        // from its own origin cancels in its coefficients; that is not this family's subject).
        const V towards = rng.unit_vector();
        const V center = kind == QuadricKind::quadric ? V(0) : e + ratio * size * towards;
        ShapeD s;
        if (kind == QuadricKind::quadric) {
            const int type = int(rng.below(4)); // ellipsoid, hyperboloids, double cone
            const bool rotated = rng.coin();
            s = random_quadric(rng, type, center, size, rotated);
        } else {
            s = random_shape(rng, kind, center, size);
        }
        const QuadricShape<T> shape = round_shape<T>(s);
        // Quadric: the origin moves instead (distance ratio·size from the quadric's centre 0).
        const V origin = kind == QuadricKind::quadric ? -(ratio * size) * towards : e;
        const V aim = aim_point(rng, s);
        out.push_back(make_case(aimed_ray<T>(rng, origin, aim, false), shape, ratio));
    }
    return out;
}

/// quadric_surface (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_surface(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 154));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    while (out.size() < n) {
        const auto kind = static_cast<QuadricKind>(rng.below(quadric_kind_count));
        const V center = rng.in_box(-4, 4);
        const double size = rng.log_uniform(-1, 0.3);
        ShapeD s = random_shape(rng, kind, center, size);
        const QuadricShape<T> shape = round_shape<T>(s);
        V p, nrm;
        if (!surface_point(rng, s, p, nrm)) continue;
        Ray<T> r;
        r.origin = pin3<T>(p);
        r.direction = pin3<T>(rng.unit_vector());
        out.push_back(make_case(r, shape));
    }
    return out;
}

/// quadric_general (see the header comment).
template <class T>
std::vector<QuadricCase<T>> quadric_general(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 155));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int type = int(rng.below(quadric_type_count));
        const bool rotated = rng.below(4) != 0;
        const V center = rng.in_box(-1, 1);
        const double size = rng.log_uniform(-1, 0.3);
        ShapeD s = random_quadric(rng, type, center, size, rotated);
        const QuadricShape<T> shape = round_shape<T>(s);
        const V e = origin_near(rng, s);
        V aim = aim_point(rng, s);
        V p, nrm;
        if (rng.below(4) == 0 && surface_point(rng, s, p, nrm)) aim = p; // through a surface point
        out.push_back(make_case(aimed_ray<T>(rng, e, aim, true), shape));
    }
    return out;
}

/// cone_apex (see the header comment).
template <class T>
std::vector<QuadricCase<T>> cone_apex(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 156));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const V center = rng.in_box(-2, 2);
        const double size = rng.log_uniform(-1, 0.3);
        const int tip = rng.below(5) == 0 ? 3 : 1 + int(rng.below(2));
        ShapeD s = random_cone(rng, center, size, 0.25, tip);
        const QuadricShape<T> shape = round_shape<T>(s);
        const Cone<double>& c = s.cone;
        const V a = c.apex - c.base;
        const double h = glm::length(a);
        // The tip end (radius 0 or small) and the axis pointing out of the cone through it.
        const bool at_apex = c.apex_radius <= c.base_radius;
        const V tip_point = at_apex ? c.apex : c.base;
        const V out_axis = (at_apex ? 1.0 : -1.0) * a / h;
        const std::uint64_t how = rng.below(5);
        V d;
        if (how <= 1) d = rng.unit_vector(); // any direction through the tip
        else if (how == 2) d = -out_axis;    // along the axis into the tip from outside
        else if (how == 3) d = out_axis;     // along the axis from inside out through the tip
        else { // along a generator through the tip
            const V radial = perpendicular(rng, out_axis);
            const V rim = at_apex ? c.base + c.base_radius * radial : c.apex + c.apex_radius * radial;
            d = glm::normalize(tip_point - rim);
        }
        if ((how == 2 || how == 3) && rng.below(10) < 7) {
            const double angle = rng.log_uniform(-9, -1);
            d = glm::normalize(d + angle * perpendicular(rng, d));
        }
        const double back = h * rng.uniform(0.5, 3);
        V e = tip_point - back * d;
        if (rng.below(10) != 0) {
            const double delta = rng.log_uniform(-12, 0);
            e += delta * h * perpendicular(rng, d);
        }
        Ray<T> r;
        r.origin = pin3<T>(e);
        r.direction = pin3<T>(d);
        // Closest approach of the rounded ray's line to the rounded tip, relative to the height.
        const V eo = widen(r.origin), dd = widen(r.direction);
        const V w = tip_point - eo;
        const double dist = glm::length(glm::cross(w, dd)) / glm::length(dd);
        out.push_back(make_case(r, shape, dist / h));
    }
    return out;
}

/// ellipsoid_aspect (see the header comment).
template <class T>
std::vector<QuadricCase<T>> ellipsoid_aspect(std::size_t n, std::uint64_t seed)
{
    using namespace detail_quadric;
    Rng rng(sub_seed(seed, 157));
    std::vector<QuadricCase<T>> out;
    out.reserve(n);
    while (out.size() < n) {
        const V center = rng.in_box(-2, 2);
        const double size = rng.log_uniform(-0.5, 0.5);
        ShapeD s = rng.below(4) == 0 ? extreme_quadric_ellipsoid(rng, center, size)
                                     : random_ellipsoid(rng, center, size, true);
        const QuadricShape<T> shape = round_shape<T>(s);
        V p, nrm;
        if (rng.coin()) {
            // Random: aimed within the ellipsoid's own box (scaled per axis, so thin ones get hit).
            const V e = origin_near(rng, s);
            V aim = s.center;
            if (s.kind == QuadricKind::ellipsoid) {
                const V u = rng.in_ball(1.2);
                aim += s.ell.radii * u;
            } else if (surface_point(rng, s, p, nrm)) {
                const double f = rng.uniform(0.8, 1.2);
                aim += f * (p - s.center);
            }
            out.push_back(make_case(aimed_ray<T>(rng, e, aim, true), shape));
            continue;
        }
        if (!surface_point(rng, s, p, nrm)) continue;
        const V tangent = perpendicular(rng, nrm);
        const double back = s.size * rng.uniform(1, 4);
        Ray<T> r;
        r.origin = pin3<T>(p - back * tangent);
        r.direction = pin3<T>(tangent);
        for (int j = 0; j < 3; ++j) {
            const int k = int(rng.below(9)) - 4;
            r.direction[j] = step(r.direction[j], k);
        }
        out.push_back(make_case(r, shape));
    }
    return out;
}

} // namespace rayproof::cases
