// conformance/cases/accel_cases.hpp — scenes and rays for the acceleration-structure families
// (issue 5): the sphereflake and its icosphere tessellation, random rays through a scene, rays
// tangent to sphere silhouettes, and secondary rays (cosine-weighted diffuse bounces and shadow
// segments toward lights) started next to exact hit points.
//
// Deterministic for a seed; values built in double and rounded once to T (to_t), so the oracle
// judges exactly what a structure and Embree receive. No CGAL here.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <rayproof/box/box.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>
#include <rayproof/scene/icosphere.hpp>
#include <rayproof/scene/sphereflake.hpp>

#include "planar_cases.hpp" // to_t
#include "rng.hpp"
#include "sphere_cases.hpp" // flake_primary_rays

namespace rayproof::cases {

/// Where a secondary ray starts: the exact hit point moved off the surface by this fraction of the
/// hit primitive's size (sphere radius, triangle's longest edge), toward the side the parent ray
/// came from. A named choice: 2^-10 of the size is ~2^14 times the rounding of a point of
/// magnitude ~size·2^10 in float (u = 2^-24), so the origin is unambiguously off the surface, and
/// far below every feature of the scenes (flake spheres touch only at tangent points).
inline constexpr double secondary_offset_fraction = 0x1p-10;

/// The sphereflake of make_sphereflake(level) as one triangle mesh: sphere i becomes
/// make_icosphere<double>(subdivisions, c_i, r_i) (80 triangles at subdivisions = 1, the issue's
/// "same flake as 80-triangle icospheres"), appended in flake order, so the triangles of sphere i
/// are [i·k, (i+1)·k) with k = icosphere_triangle_count(subdivisions). Returned in double (the
/// runner snaps it to float with snap_to_float).
inline TriangleMesh<double> icosphere_flake(int level, int subdivisions = 1)
{
    const SphereFlake<double> flake = make_sphereflake<double>(level);
    TriangleMesh<double> out;
    out.vertices.reserve(flake.spheres.size() * icosphere_vertex_count(subdivisions));
    out.triangles.reserve(flake.spheres.size() * icosphere_triangle_count(subdivisions));
    for (const Sphere<double>& s : flake.spheres) {
        const TriangleMesh<double> m = make_icosphere<double>(subdivisions, s.center, s.radius);
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
        for (const auto& t : m.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
    return out;
}

/// Bounding box (double) of spheres: centre ± radius per axis (as doubles; only steers ray
/// generation).
template <class T>
Box<double> scene_bounds(const std::vector<Sphere<T>>& spheres)
{
    Box<double> b;
    for (const Sphere<T>& s : spheres) {
        const Vec3<double> c(s.center);
        b.lo = glm::min(b.lo, c - double(s.radius));
        b.hi = glm::max(b.hi, c + double(s.radius));
    }
    return b;
}

/// Bounding box (double) of a mesh's vertices.
template <class T>
Box<double> scene_bounds(const TriangleMesh<T>& mesh)
{
    Box<double> b;
    for (const Vec3<T>& v : mesh.vertices) {
        b.lo = glm::min(b.lo, Vec3<double>(v));
        b.hi = glm::max(b.hi, Vec3<double>(v));
    }
    return b;
}

/// About n primary rays of a view: the pixel centres of a square image of side ceil(sqrt(n))
/// (flake_primary_rays; t_min = 0, t_max = +inf).
template <class T>
std::vector<Ray<T>> view_rays(const View& view, std::size_t n)
{
    const int side = std::max(1, int(std::ceil(std::sqrt(double(n)))));
    return flake_primary_rays<T>(view, side, side);
}

/// n random rays through a scene with bounding box b (R = half its diagonal): origins uniform in
/// the ball of radius 2R about the centre (so some start inside the scene), directions toward a
/// uniform point of the box, both rounded to T; t_min = 0, t_max = +inf.
template <class T>
std::vector<Ray<T>> scene_rays(const Box<double>& b, std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 51));
    const Vec3<double> c = 0.5 * (b.lo + b.hi);
    const double radius = 0.5 * glm::length(b.hi - b.lo);
    std::vector<Ray<T>> out;
    out.reserve(n);
    while (out.size() < n) {
        const Vec3<double> o = c + rng.in_ball(2 * radius);
        const double x = rng.uniform(b.lo.x, b.hi.x);
        const double y = rng.uniform(b.lo.y, b.hi.y);
        const double z = rng.uniform(b.lo.z, b.hi.z);
        Ray<T> r;
        r.origin = to_t<T>(o);
        r.direction = to_t<T>(Vec3<double>(x, y, z) - Vec3<double>(r.origin));
        if (glm::dot(Vec3<double>(r.direction), Vec3<double>(r.direction)) > 0) out.push_back(r);
    }
    return out;
}

/// n rays tangent to the silhouettes of random spheres, seen from random points outside the
/// scene: origin o uniform on the sphere of radius 3R about the centre of b (R = half its
/// diagonal), sphere s uniform among `spheres`; the direction is the exact tangent direction
/// cos θ ŵ + sin θ u (ŵ = unit(c - o), sin θ = r/|c - o|, u a random unit vector orthogonal to
/// ŵ) computed in double and rounded to T, so the T ray passes within rounding of the silhouette
/// circle: its exact answer is a hit or a miss by a hair (or another sphere in front).
/// t_min = 0, t_max = +inf.
template <class T>
std::vector<Ray<T>> silhouette_rays(const std::vector<Sphere<T>>& spheres, const Box<double>& b, std::size_t n,
                                    std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 52));
    const Vec3<double> centre = 0.5 * (b.lo + b.hi);
    const double radius = 0.5 * glm::length(b.hi - b.lo);
    std::vector<Ray<T>> out;
    out.reserve(n);
    while (out.size() < n && !spheres.empty()) {
        const Sphere<T>& s = spheres[rng.below(spheres.size())];
        const Vec3<T> o = to_t<T>(centre + 3 * radius * rng.unit_vector());
        const Vec3<double> w = Vec3<double>(s.center) - Vec3<double>(o);
        const double dist = glm::length(w);
        if (!(dist > double(s.radius))) continue;
        const Vec3<double> wh = w / dist;
        Vec3<double> u = rng.unit_vector();
        u -= glm::dot(u, wh) * wh;
        const double lu = glm::length(u);
        if (!(lu > 0x1p-10)) continue; // nearly parallel draw: too little left to normalise
        u /= lu;
        const double sin_t = double(s.radius) / dist;
        const double cos_t = std::sqrt(std::max(0.0, 1 - sin_t * sin_t));
        Ray<T> r;
        r.origin = o;
        r.direction = to_t<T>(cos_t * wh + sin_t * u);
        out.push_back(r);
    }
    return out;
}

/// An exact hit a secondary ray starts next to: the point (double, from the oracle's exact t
/// rounded to double), the surface's unit normal there (any orientation) and the primitive's size.
struct SurfacePoint {
    Vec3<double> point, normal, incoming; // incoming: the parent ray's direction
    double size = 0;
};

/// The start of a secondary ray: the point moved by secondary_offset_fraction·size along the
/// normal, to the side the parent ray came from (against `incoming`); `side` gets that unit normal.
inline Vec3<double> secondary_origin(const SurfacePoint& s, Vec3<double>& side)
{
    side = glm::dot(s.normal, s.incoming) > 0 ? -s.normal : s.normal;
    return s.point + (secondary_offset_fraction * s.size) * side;
}

/// A cosine-weighted diffuse bounce at s (Malley's method: a uniform point of the unit disc
/// lifted to the hemisphere about the side normal), origin and direction rounded to T;
/// t_min = 0, t_max = +inf.
template <class T>
Ray<T> diffuse_ray(Rng& rng, const SurfacePoint& s)
{
    Vec3<double> n;
    const Vec3<double> o = secondary_origin(s, n);
    const Vec3<double> a = std::abs(n.x) < 0.5 ? Vec3<double>(1, 0, 0) : Vec3<double>(0, 1, 0);
    const Vec3<double> tx = glm::normalize(glm::cross(n, a));
    const Vec3<double> ty = glm::cross(n, tx);
    double x = 0, y = 0;
    do {
        x = rng.uniform(-1, 1);
        y = rng.uniform(-1, 1);
    } while (x * x + y * y > 1);
    const double z = std::sqrt(std::max(0.0, 1 - x * x - y * y));
    Ray<T> r;
    r.origin = to_t<T>(o);
    r.direction = to_t<T>(x * tx + y * ty + z * n);
    if (!(glm::dot(Vec3<double>(r.direction), Vec3<double>(r.direction)) > 0)) r.direction = to_t<T>(n);
    return r;
}

/// A shadow segment from next to s toward the light: direction = light - origin (in T), t_min = 0,
/// t_max = the largest T below 1 (the light itself is not an occluder).
template <class T>
Ray<T> shadow_ray(const SurfacePoint& s, const Vec3<double>& light)
{
    Vec3<double> n;
    Ray<T> r;
    r.origin = to_t<T>(secondary_origin(s, n));
    r.direction = to_t<T>(light - Vec3<double>(r.origin));
    r.t_max = std::nextafter(T(1), T(0));
    return r;
}

/// Three lights for a scene without its own: on the sphere of radius 3R about the centre of b.
inline std::array<Vec3<double>, 3> scene_lights(const Box<double>& b)
{
    const Vec3<double> c = 0.5 * (b.lo + b.hi);
    const double radius = 0.5 * glm::length(b.hi - b.lo);
    return {c + 3 * radius * glm::normalize(Vec3<double>(4, 3, 2)),
            c + 3 * radius * glm::normalize(Vec3<double>(1, -4, 4)),
            c + 3 * radius * glm::normalize(Vec3<double>(-3, 1, 5))};
}

} // namespace rayproof::cases
