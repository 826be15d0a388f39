// conformance/cases/planar_cases.hpp — case families for planes, polygons, triangles and boxes.
//
// Deterministic for a seed; values built in double and rounded to T, so the oracle judges exactly
// what a method receives. "Aimed exactly" rays are constructed so that origin + 1·direction is the
// target point with no rounding (checked; see exact_aim), which puts the exact answer on a
// decision boundary (edge, vertex, corner) where floating-point methods fail.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/box/box.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/detail/materialize.hpp>
#include <rayproof/plane/plane.hpp>
#include <rayproof/polygon/polygon.hpp>
#include <rayproof/ray.hpp>
#include <rayproof/triangle/triangle.hpp>

#include "rng.hpp"

namespace rayproof::cases {

template <class T, class Shape>
struct ShapeCase {
    Ray<T> ray;
    Shape shape;
};

/// v rounded to T, each component pinned (detail::pin): GCC 12.2's SLP vectoriser otherwise drops
/// double(float(x)) round trips in callers (the library's Bug 3), and exact_aim<float> then built
/// rays that were not float (found by the planar benchmark).
template <class T>
Vec3<T> to_t(const Vec3<double>& v)
{
    Vec3<T> r(static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z));
    detail::pin(r);
    return r;
}

/// A ray with origin + 1·direction == target exactly in real arithmetic, origin and direction of
/// type T, the target given as doubles (it must be reachable: e.g. T values, or midpoints of float
/// values). The origin is the target minus a random offset of about `distance` (halved on each
/// failed attempt: a shorter offset needs fewer bits), rounded to T; the direction is
/// target - origin, rounded to T; accepted only if the sum is exact (checked with ExactFloat).
/// Nothing if no attempt is exact.
template <class T>
std::optional<Ray<T>> exact_aim(Rng& rng, const Vec3<double>& target, double distance)
{
    using X = detail::ExactFloat;
    for (int attempt = 0; attempt < 24; ++attempt, distance *= 0.5) {
        const Vec3<double> offset = rng.unit_vector() * distance;
        const Vec3<T> o = to_t<T>(target - offset);
        const Vec3<T> d = to_t<T>(target - Vec3<double>(o));
        bool exact = glm::dot(Vec3<double>(d), Vec3<double>(d)) > 0;
        for (int i = 0; i < 3 && exact; ++i)
            exact = (X(double(o[i])) + X(double(d[i])) - X(target[i])).sign() == 0;
        if (exact) {
            Ray<T> r;
            r.origin = o;
            r.direction = d;
            r.t_min = T(0);
            return r;
        }
    }
    return std::nullopt;
}

/// Random points with log-uniform magnitude in [10^lo, 10^hi] per coordinate (random signs).
inline Vec3<double> log_point(Rng& rng, double lo, double hi)
{
    const double s = rng.log_uniform(lo, hi);
    return s * rng.in_box(-1, 1);
}

// ---- planes ------------------------------------------------------------------------------------

/// Random planes and rays; coordinates scale log-uniform over [1e-8, 1e8]; a third of the rays
/// nearly parallel to the plane (grazing: n·d ~ 1e-6..1e-12 relative), a sixth with direction
/// components exactly +0 and -0.
template <class T>
std::vector<ShapeCase<T, Plane<T>>> plane_cases(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 21));
    std::vector<ShapeCase<T, Plane<T>>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double scale = rng.log_uniform(-8, 8);
        const Vec3<double> nrm = rng.unit_vector();
        const Vec3<double> p0 = scale * rng.in_box(-1, 1);
        ShapeCase<T, Plane<T>> k;
        k.shape.normal = to_t<T>(nrm * rng.log_uniform(-2, 2));
        k.shape.d = static_cast<T>(-glm::dot(nrm * double(glm::length(Vec3<double>(k.shape.normal))), p0));
        const Vec3<double> u = rng.unit_vector(); // one draw per statement: a defined order on every compiler
        const Vec3<double> e = p0 + scale * u * rng.uniform(0.1, 10);
        Vec3<double> d = rng.unit_vector();
        const std::uint64_t kind = rng.below(6);
        if (kind < 2) { // grazing: remove most of the normal component
            d = d - glm::dot(d, nrm) * nrm * (1 - rng.log_uniform(-12, -6));
        } else if (kind == 2) { // axis-parallel with signed zeros
            const int axis = int(rng.below(3));
            d = Vec3<double>(0);
            d[axis] = rng.coin() ? 1 : -1;
        }
        k.ray.origin = to_t<T>(e);
        k.ray.direction = to_t<T>(d);
        if (kind == 2)
            for (int a = 0; a < 3; ++a)
                if (k.ray.direction[a] == T(0) && rng.coin()) k.ray.direction[a] = -T(0);
        out.push_back(k);
    }
    return out;
}

// ---- polygons ----------------------------------------------------------------------------------

/// A concave comb with `teeth` teeth (2 + 4·teeth vertices; 36 teeth = 146, like the concave
/// 144-vertex faces of real NFF scenes), in the z = 0 plane, spanning [0, 1]^2 — vertices on a dyadic grid so they are exact.
inline std::vector<Vec3<double>> comb_polygon(int teeth)
{
    std::vector<Vec3<double>> v;
    const double w = 1.0 / (2 * teeth);
    v.push_back({0, 0, 0});
    v.push_back({1, 0, 0});
    for (int t = teeth - 1; t >= 0; --t) {
        const double x1 = (2 * t + 2) * w, x0 = (2 * t + 1) * w, xm = (2 * t) * w;
        v.push_back({x1, 1, 0});
        v.push_back({x0, 1, 0});
        v.push_back({x0, 0.25, 0});
        v.push_back({xm, 0.25, 0});
    }
    return v;
}

/// A regular star (concave) with `points` points, radii r_in < r_out, in the z = 0 plane.
inline std::vector<Vec3<double>> star_polygon(int points, double r_in, double r_out)
{
    std::vector<Vec3<double>> v;
    for (int i = 0; i < 2 * points; ++i) {
        const double a = 3.141592653589793 * i / points;
        const double r = (i % 2) ? r_in : r_out;
        v.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    return v;
}

/// Polygon cases: a comb, a star and a random convex polygon, rigidly rotated to a random
/// orientation and scaled; rays aimed at random interior points, at vertices and at edge
/// midpoints (exactly, where exact_aim succeeds), plus random rays. The plane is z = 0 rotated:
/// computed in double and rounded (the polygon is defined by the rounded plane).
template <class T>
std::vector<ShapeCase<T, Polygon<T>>> polygon_cases(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 22));
    std::vector<ShapeCase<T, Polygon<T>>> out;
    out.reserve(n);
    const std::vector<Vec3<double>> shapes[3] = {comb_polygon(36), star_polygon(7, 0.4, 1.0),
                                                  star_polygon(3, 0.5, 0.500001)};
    for (std::size_t i = 0; i < n; ++i) {
        const auto& base = shapes[rng.below(3)];
        // Axis-aligned placements keep vertices exact (edge midpoints exact too); a third are
        // rotated (then vertices round and only the projection defines the polygon).
        const bool rotate = rng.below(3) == 0;
        const int axis = int(rng.below(3));
        const double scale = std::ldexp(1.0, int(rng.below(20)) - 10);
        Polygon<T> poly;
        std::vector<Vec3<double>> verts;
        for (const Vec3<double>& v : base) {
            Vec3<double> p = v * scale;
            if (axis == 0) p = {p.z, p.x, p.y};
            if (axis == 1) p = {p.x, p.z, p.y};
            verts.push_back(p);
        }
        Vec3<double> nrm(0);
        nrm[axis] = 1;
        if (rotate) {
            const Vec3<double> k = rng.unit_vector();
            const double ang = rng.uniform(0, 3.14159);
            auto rot = [&](const Vec3<double>& v) {
                return v * std::cos(ang) + glm::cross(k, v) * std::sin(ang) + k * glm::dot(k, v) * (1 - std::cos(ang));
            };
            for (auto& v : verts) v = rot(v);
            nrm = rot(nrm);
        }
        for (const auto& v : verts) poly.vertices.push_back(to_t<T>(v));
        poly.plane.normal = to_t<T>(nrm);
        poly.plane.d = static_cast<T>(-glm::dot(Vec3<double>(poly.plane.normal), Vec3<double>(poly.vertices[0])));
        ShapeCase<T, Polygon<T>> k;
        k.shape = poly;
        const std::uint64_t kind = rng.below(4);
        Vec3<double> target;
        const std::size_t nv = verts.size();
        const std::size_t j = rng.below(nv);
        if (kind == 0) target = Vec3<double>(poly.vertices[j]);
        else if (kind == 1) target = (Vec3<double>(poly.vertices[j]) + Vec3<double>(poly.vertices[(j + 1) % nv])) * 0.5;
        else {
            const double wa = rng.uniform(0, 1), wb = rng.uniform(0, 1); // declarators are sequenced
            target = verts[j] * wa + verts[(j + 1) % nv] * wb * 0.5;
        }
        std::optional<Ray<T>> r = exact_aim<T>(rng, target, scale * 4);
        if (!r) {
            r = Ray<T>{};
            r->origin = to_t<T>(target + nrm * scale + rng.in_ball(scale));
            r->direction = to_t<T>(target - Vec3<double>(r->origin));
        }
        k.ray = *r;
        out.push_back(k);
    }
    return out;
}

// ---- triangles ---------------------------------------------------------------------------------

/// Random triangles (log-uniform scale 1e-8..1e8, a tenth degenerate: collinear or repeated
/// vertices) with rays aimed at interior points, vertices, edge midpoints (exactly where
/// exact_aim succeeds), grazing the plane, and axis-parallel with signed zeros.
template <class T>
std::vector<ShapeCase<T, Triangle<T>>> triangle_cases(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 23));
    std::vector<ShapeCase<T, Triangle<T>>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double scale = rng.log_uniform(-8, 8);
        const Vec3<double> c = scale * rng.in_box(-4, 4);
        Vec3<double> v[3] = {c + scale * rng.in_box(-1, 1), c + scale * rng.in_box(-1, 1), c + scale * rng.in_box(-1, 1)};
        const std::uint64_t degenerate = rng.below(10);
        if (degenerate == 0) v[2] = v[0] + (v[1] - v[0]) * 0.5; // collinear (exact for dyadic)
        if (degenerate == 1) v[2] = v[1];
        ShapeCase<T, Triangle<T>> k;
        k.shape = {to_t<T>(v[0]), to_t<T>(v[1]), to_t<T>(v[2])};
        const Vec3<double> w[3] = {Vec3<double>(k.shape.v0), Vec3<double>(k.shape.v1), Vec3<double>(k.shape.v2)};
        const std::uint64_t kind = rng.below(6);
        Vec3<double> target;
        if (kind == 0) target = w[rng.below(3)];
        else if (kind == 1) {
            const std::size_t a = rng.below(3);
            target = (w[a] + w[(a + 1) % 3]) * 0.5;
        } else {
            double b1 = rng.uniform(0, 1), b2 = rng.uniform(0, 1);
            if (b1 + b2 > 1) { b1 = 1 - b1; b2 = 1 - b2; }
            target = w[0] + b1 * (w[1] - w[0]) + b2 * (w[2] - w[0]);
        }
        std::optional<Ray<T>> r;
        if (kind <= 1) r = exact_aim<T>(rng, target, scale * 3);
        if (!r) {
            Ray<T> q;
            Vec3<double> dir = rng.unit_vector();
            if (kind == 4) { // grazing: nearly in the plane
                const Vec3<double> nrm = glm::cross(w[1] - w[0], w[2] - w[0]);
                const double nl = glm::length(nrm);
                if (nl > 0) dir = dir - glm::dot(dir, nrm / nl) * (nrm / nl) * (1 - rng.log_uniform(-12, -5));
            } else if (kind == 5) {
                dir = Vec3<double>(0);
                dir[int(rng.below(3))] = rng.coin() ? 1 : -1;
            }
            q.origin = to_t<T>(target - dir * scale * rng.uniform(0.5, 4));
            q.direction = to_t<T>(dir);
            if (kind == 5)
                for (int a = 0; a < 3; ++a)
                    if (q.direction[a] == T(0) && rng.coin()) q.direction[a] = -T(0);
            r = q;
        }
        k.ray = *r;
        out.push_back(k);
    }
    return out;
}

// ---- boxes -------------------------------------------------------------------------------------

/// Boxes with log-uniform scale 1e-8..1e8 (dyadic extents, so corners are exact); rays aimed
/// exactly at corners (where the naive slab test misses), at edge midpoints and face points,
/// axis-parallel rays with the origin exactly on a slab plane and direction components +0/-0,
/// and random rays.
template <class T>
std::vector<ShapeCase<T, Box<T>>> box_cases(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 24));
    std::vector<ShapeCase<T, Box<T>>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int e2 = int(rng.below(53)) - 26; // 2^-26 .. 2^26 ~ 1e-8 .. 1e8
        const double s = std::ldexp(1.0, e2);
        // One draw per declarator: constructor arguments have no defined evaluation order, and the
        // cases must be the same whatever the compiler (regression: GCC and clang built different
        // box cases from one seed).
        Vec3<double> lo, ext;
        for (int a = 0; a < 3; ++a) lo[a] = s * std::round(rng.uniform(-64, 64));
        for (int a = 0; a < 3; ++a) ext[a] = s * (1 + std::round(rng.uniform(0, 63)));
        ShapeCase<T, Box<T>> k;
        k.shape.lo = to_t<T>(lo);
        k.shape.hi = to_t<T>(lo + ext);
        const std::uint64_t kind = rng.below(5);
        const Vec3<double> blo(k.shape.lo), bhi(k.shape.hi);
        Vec3<double> target;
        for (int a = 0; a < 3; ++a) {
            const double r = rng.uniform(0, 1);
            target[a] = blo[a] + r * (bhi[a] - blo[a]);
        }
        if (kind == 0) // corner
            for (int a = 0; a < 3; ++a) target[a] = rng.coin() ? blo[a] : bhi[a];
        if (kind == 1) { // edge: two coordinates on bounds
            const int free_axis = int(rng.below(3));
            for (int a = 0; a < 3; ++a)
                if (a != free_axis) target[a] = rng.coin() ? blo[a] : bhi[a];
        }
        if (kind == 2) { // face
            const int a = int(rng.below(3));
            target[a] = rng.coin() ? blo[a] : bhi[a];
        }
        std::optional<Ray<T>> r;
        if (kind <= 2) r = exact_aim<T>(rng, target, s * 256);
        if (!r) {
            Ray<T> q;
            if (kind == 3) { // axis-parallel, origin on a slab plane of another axis, signed zeros
                const int a = int(rng.below(3));
                Vec3<double> d(0);
                d[a] = rng.coin() ? 1 : -1;
                Vec3<double> o = target - d * (s * 100);
                const int b = (a + 1 + int(rng.below(2))) % 3;
                o[b] = rng.coin() ? blo[b] : bhi[b];
                q.origin = to_t<T>(o);
                q.direction = to_t<T>(d);
                for (int c = 0; c < 3; ++c)
                    if (q.direction[c] == T(0) && rng.coin()) q.direction[c] = -T(0);
            } else {
                const Vec3<double> u = rng.unit_vector();
                q.origin = to_t<T>(target + u * (s * rng.uniform(80, 400)));
                q.direction = to_t<T>(target - Vec3<double>(q.origin));
            }
            r = q;
        }
        k.ray = *r;
        out.push_back(k);
    }
    return out;
}

} // namespace rayproof::cases
