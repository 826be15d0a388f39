// tools/bench/accel_rays.hpp — the ray sets of rayproof-bench-accel: primary rays of the SPD view,
// the same rays shuffled, one cosine-weighted diffuse bounce per primary hit, and shadow rays
// from the primary hits toward the SPD lights. Generated once per scene; every structure then
// traces exactly the same arrays.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <rayproof/camera.hpp>
#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/hit.hpp>
#include <rayproof/ray.hpp>
#include <rayproof/sphere/sphere.hpp>
#include <rayproof/triangle/triangle.hpp>

#include "rng.hpp"

namespace rayproof::bench {

/// A computed surface point and a per-component bound on its distance to an exact point of the
/// surface: |p_a - p*_a| <= err_a for some p* exactly on the primitive (sphere, triangle plane).
struct PointWithError {
    Vec3<float> p{};
    Vec3<float> err{};
};

namespace detail_rays {

// The bounds below are evaluated in double from non-negative terms; the evaluation itself has
// relative error <= γ_d(3) (at most three roundings on any term's path), covered by this factor
// before the bound is rounded up to float.
inline double cover_evaluation(double bound) noexcept
{
    return bound * (1.0 + rayproof::detail::gamma<double>(3));
}

} // namespace detail_rays

/// The hit point on a sphere, reprojected onto it (pbrt-v4, "Bounding Intersection Point Error",
/// reprojection of the sphere hit). Contract: err bounds the distance per component from p to a
/// point exactly on the stored sphere (c, r), whatever the error of hit.t.
///
/// Derivation. In double, q = (o - c) + t·d and q' = q·(r/‖q‖). q'/(1+θ) is exactly at distance
/// r from the centre in q's direction, with |θ| <= γ_d(5): the sum of three squares carries γ_3,
/// the square root halves it and adds one rounding, the quotient and the product one each
/// (pbrt-v4's γ_5); hence |q'_a - q*_a| <= γ_5/(1-γ_5)·|q'_a| <= γ_d(6)·|q'_a|. The point
/// c + q' is rounded once in double (γ_d(1)·|p_a|) and once to float, whose error
/// |p_d - p_f| is taken exactly (detail::narrow). err_a is the sum, evaluated in double, covered
/// (cover_evaluation) and rounded up to float.
inline PointWithError sphere_hit_point(const Ray<float>& ray, const Hit<float>& hit, const Sphere<float>& s)
{
    using rayproof::detail::gamma;
    const Vec3<double> c = widen<double>(s.center);
    const Vec3<double> q = (widen<double>(ray.origin) - c) + double(hit.t) * widen<double>(ray.direction);
    const Vec3<double> qr = q * (double(s.radius) / std::sqrt(glm::dot(q, q)));
    const Vec3<double> pd = c + qr;
    PointWithError out;
    for (int a = 0; a < 3; ++a) {
        double rounding = 0;
        out.p[a] = rayproof::detail::narrow<float>(pd[a], rounding);
        const double e = gamma<double>(6) * std::abs(qr[a]) + gamma<double>(1) * std::abs(pd[a]) + rounding;
        out.err[a] = rayproof::detail::round_bound_up<float>(detail_rays::cover_evaluation(e));
    }
    return out;
}

/// The hit point on a triangle from the hit's barycentrics (pbrt-v4's barycentric point).
/// Contract: err bounds the distance per component from p to the point
/// p* = (1 - u - v)·v0 + u·v1 + v·v2 with the exact weights of the reported u, v: they sum to 1
/// exactly, so p* lies exactly on the triangle's plane (whatever the error of u, v).
///
/// Derivation. In double, b0 = (1 - u) - v: |b0 - b0*| <= γ_d(2)·(1 + |u| + |v|). The point
/// b0·v0 + u·v1 + v·v2 (three products, two sums) has error <= γ_d(3)·Σ|b_i·v_i,a| against the
/// exact combination of the computed b0, plus |b0 - b0*|·|v0_a|; then the rounding to float,
/// taken exactly (detail::narrow). Evaluated in double, covered and rounded up to float.
inline PointWithError triangle_hit_point(const Hit<float>& hit, const Triangle<float>& tri)
{
    using rayproof::detail::gamma;
    const double u = hit.u, v = hit.v;
    const double b0 = (1.0 - u) - v;
    const Vec3<double> v0 = widen<double>(tri.v0), v1 = widen<double>(tri.v1), v2 = widen<double>(tri.v2);
    const Vec3<double> pd = b0 * v0 + u * v1 + v * v2;
    PointWithError out;
    for (int a = 0; a < 3; ++a) {
        double rounding = 0;
        out.p[a] = rayproof::detail::narrow<float>(pd[a], rounding);
        const double e = gamma<double>(2) * (1.0 + std::abs(u) + std::abs(v)) * std::abs(v0[a]) +
                         gamma<double>(3) * (std::abs(b0 * v0[a]) + std::abs(u * v1[a]) + std::abs(v * v2[a])) +
                         rounding;
        out.err[a] = rayproof::detail::round_bound_up<float>(detail_rays::cover_evaluation(e));
    }
    return out;
}

/// A ray origin on the side of the surface that `w` points to (pbrt-v4's OffsetRayOrigin).
/// Contract: the whole error box {p ± err} lies within δ = Σ|n_a|·err_a of the plane through p
/// with normal n, so p + δ·n (δ·n toward w's side of the surface) is at least as far from the
/// surface as the exact point p* is, on w's side; each component is then rounded one float
/// further away from p (next_up/next_down), which covers the rounding of p + δ·n itself. n is
/// the computed unit normal (its own error, a few float ulps, is second order against that last
/// step). δ is evaluated in double, covered and rounded up to float.
inline Vec3<float> offset_ray_origin(const PointWithError& pe, const Vec3<float>& n, const Vec3<double>& w)
{
    double d = 0;
    for (int a = 0; a < 3; ++a) d += std::abs(double(n[a])) * double(pe.err[a]);
    const float delta = rayproof::detail::round_bound_up<float>(detail_rays::cover_evaluation(d));
    const bool flip = glm::dot(widen<double>(n), w) < 0;
    Vec3<float> po;
    for (int a = 0; a < 3; ++a) {
        const float off = flip ? -(delta * n[a]) : delta * n[a];
        po[a] = pe.p[a] + off;
        if (off > 0) po[a] = rayproof::detail::next_up(po[a]);
        else if (off < 0) po[a] = rayproof::detail::next_down(po[a]);
    }
    return po;
}

/// A cosine-weighted direction about the unit normal n (Malley's method: a uniform point of the
/// unit disk, (r cos φ, r sin φ) with r = sqrt(u1), φ = 2π u2, lifted to the hemisphere), in the
/// orthonormal basis of Duff et al., "Building an Orthonormal Basis, Revisited" (JCGT 2017).
/// Unit up to double rounding; u1, u2 in [0, 1).
inline Vec3<double> cosine_direction(const Vec3<double>& n, double u1, double u2)
{
    constexpr double two_pi = 6.283185307179586476925;
    const double r = std::sqrt(u1), phi = two_pi * u2;
    const double x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0, 1.0 - u1));
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    const Vec3<double> t(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const Vec3<double> s(b, sign + n.y * n.y * a, -n.y);
    return x * t + y * s + z * n;
}

/// The four ray sets of one scene (float: the precision Embree traces).
struct RaySets {
    std::vector<Ray<float>> primary;  // row-major, width x width, from the SPD eye
    std::vector<Ray<float>> shuffled; // the same rays, Fisher–Yates shuffled (fixed seed)
    std::vector<Ray<float>> diffuse;  // one cosine-weighted bounce per primary hit (closest hit)
    std::vector<Ray<float>> shadow;   // primary hit -> each SPD light in front of it (any hit)
    std::vector<std::uint32_t> diffuse_source, shadow_source; // the primitive each ray leaves
    std::size_t primary_hits = 0;
};

/// The ray sets of one scene. `closest(ray) -> std::optional<Hit<float>>` finds a primary hit
/// (the caller uses rayproof's BVH with the robust method: certified spheres, watertight
/// triangles); `hit_point(ray, hit) -> PointWithError` reconstructs its point (sphere_hit_point,
/// triangle_hit_point). For every primary hit, in row-major order: the normal is turned toward
/// the incoming ray (n_f), the bounce direction drawn by cosine_direction about n_f with two
/// uniforms of Rng(sub_seed(seed, 2)), its origin offset by offset_ray_origin, t in (0, +inf];
/// for each light L with n_f·(L - p) > 0 (a renderer skips lights behind the surface) a shadow
/// ray from the offset origin with direction L - origin and t in (0, largest float below 1]
/// (the light itself excluded, see ray.hpp). The shuffle uses Rng(sub_seed(seed, 1)).
template <class Closest, class HitPoint>
RaySets make_ray_sets(const View& view, int width, std::uint64_t seed, const std::array<Vec3<float>, 3>& lights,
                      Closest&& closest, HitPoint&& hit_point)
{
    RaySets s;
    View v = view;
    v.width = width;
    v.height = width;
    const Camera<float> cam(v);
    s.primary.reserve(std::size_t(width) * std::size_t(width));
    for (int j = 0; j < width; ++j)
        for (int i = 0; i < width; ++i) s.primary.push_back(cam.primary_ray(i, j));

    s.shuffled = s.primary;
    rayproof::cases::Rng shuffle_rng(rayproof::cases::sub_seed(seed, 1));
    for (std::size_t i = s.shuffled.size(); i > 1; --i) std::swap(s.shuffled[i - 1], s.shuffled[shuffle_rng.below(i)]);

    rayproof::cases::Rng bounce_rng(rayproof::cases::sub_seed(seed, 2));
    const float below_one = rayproof::detail::next_down(1.0f);
    for (const Ray<float>& ray : s.primary) {
        const std::optional<Hit<float>> h = closest(ray);
        if (!h) continue;
        ++s.primary_hits;
        const PointWithError pe = hit_point(ray, *h);
        const Vec3<float> nf = glm::dot(h->normal, ray.direction) > 0 ? -h->normal : h->normal;
        const double u1 = bounce_rng.uniform();
        const double u2 = bounce_rng.uniform();
        const Vec3<double> w = cosine_direction(widen<double>(nf), u1, u2);
        s.diffuse.push_back(Ray<float>{offset_ray_origin(pe, nf, w), Vec3<float>(w), 0.0f,
                                       std::numeric_limits<float>::infinity()});
        s.diffuse_source.push_back(h->primitive);
        for (const Vec3<float>& light : lights) {
            const Vec3<double> to_light = widen<double>(light) - widen<double>(pe.p);
            if (!(glm::dot(widen<double>(nf), to_light) > 0)) continue;
            const Vec3<float> o = offset_ray_origin(pe, nf, to_light);
            const Vec3<double> d = widen<double>(light) - widen<double>(o);
            s.shadow.push_back(Ray<float>{o, Vec3<float>(d), 0.0f, below_one});
            s.shadow_source.push_back(h->primitive);
        }
    }
    return s;
}

} // namespace rayproof::bench
