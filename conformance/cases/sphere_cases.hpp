// conformance/cases/sphere_cases.hpp — the ray–sphere case families of the conformance suite.
//
// Every family is deterministic for a given seed. Values are built in double and rounded to T,
// so the oracle judges exactly what a method receives. No CGAL here: the benchmark and the fuzz
// seed writer use these generators too.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <rayproof/camera.hpp>
#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/sphere.hpp>

#include "rng.hpp"

namespace rayproof::cases {

/// One ray–sphere test. `ratio` is |centre - origin| / radius as generated (the x axis of the
/// stability chart); NaN where it means nothing.
template <class T>
struct SphereCase {
    Ray<T> ray;
    Sphere<T> sphere;
    double ratio = std::numeric_limits<double>::quiet_NaN();
};

template <class T>
Vec3<T> round_vec(const Vec3<double>& v)
{
    return Vec3<T>(static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z));
}

/// Move x by k representable steps of T (k may be negative).
template <class T>
T nudge(T x, int k)
{
    for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<T>::infinity());
    for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<T>::infinity());
    return x;
}

/// (b) Far tiny spheres: distance/radius log-uniform in [1, 1e8], radius log-uniform in
/// [1e-2, 1e2], origins uniform in [-10, 10]^3 (so centre - origin rounds), unit directions aimed
/// at a uniform point of the ball of 1.5 radii about the centre (about 30 % hits).
template <class T>
std::vector<SphereCase<T>> far_tiny(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 2));
    std::vector<SphereCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double ratio = rng.log_uniform(0, 8);
        const double r = rng.log_uniform(-2, 2);
        const Vec3<double> e = rng.in_box(-10, 10);
        const Vec3<double> c = e + ratio * r * rng.unit_vector();
        const Vec3<double> aim = c + rng.in_ball(1.5 * r);
        SphereCase<T> k;
        k.ray.origin = round_vec<T>(e);
        k.ray.direction = round_vec<T>(glm::normalize(aim - e));
        k.sphere = {round_vec<T>(c), static_cast<T>(r)};
        k.ratio = ratio;
        out.push_back(k);
    }
    return out;
}

/// (c) Grazing rays: the exact tangent direction from the origin (computed in double), rounded
/// to T and then every component moved by a random -4..4 ULP; distance/radius log-uniform in
/// [2, 1e4]. About half hit; nearly all are within a few ULP of the silhouette.
template <class T>
std::vector<SphereCase<T>> grazing(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 3));
    std::vector<SphereCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double ratio = rng.log_uniform(std::log10(2.0), 4);
        const double r = rng.log_uniform(-1, 1);
        const Vec3<double> e = rng.in_box(-4, 4);
        const Vec3<double> axis = rng.unit_vector();
        const Vec3<double> c = e + ratio * r * axis;
        // Orthonormal pair perpendicular to the axis.
        const Vec3<double> helper = std::abs(axis.x) < 0.9 ? Vec3<double>(1, 0, 0) : Vec3<double>(0, 1, 0);
        const Vec3<double> p1 = glm::normalize(glm::cross(axis, helper));
        const Vec3<double> p2 = glm::cross(axis, p1);
        const double phi = rng.uniform(0, 6.283185307179586);
        const double sin_t = 1.0 / ratio, cos_t = std::sqrt(1.0 - sin_t * sin_t);
        const Vec3<double> d = cos_t * axis + sin_t * (std::cos(phi) * p1 + std::sin(phi) * p2);
        SphereCase<T> k;
        k.ray.origin = round_vec<T>(e);
        Vec3<T> dt = round_vec<T>(d);
        for (int j = 0; j < 3; ++j) dt[j] = nudge(dt[j], int(rng.below(9)) - 4);
        k.ray.direction = dt;
        k.sphere = {round_vec<T>(c), static_cast<T>(r)};
        k.ratio = ratio;
        out.push_back(k);
    }
    return out;
}

/// (d) Origins on the surface (secondary rays): origin = centre + R·n rounded to T (so it lies
/// just inside or just outside), t_min = 0, directions uniform on the sphere (half leave, half
/// enter). The exact answer for leaving rays depends on which side the rounded origin fell.
template <class T>
std::vector<SphereCase<T>> surface_origin(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 4));
    std::vector<SphereCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = rng.log_uniform(-2, 2);
        const Vec3<double> c = rng.in_box(-10, 10);
        const Vec3<double> nrm = rng.unit_vector();
        SphereCase<T> k;
        k.sphere = {round_vec<T>(c), static_cast<T>(r)};
        k.ray.origin = round_vec<T>(c + r * nrm);
        k.ray.direction = round_vec<T>(rng.unit_vector());
        k.ray.t_min = T(0);
        k.ratio = 1.0;
        out.push_back(k);
    }
    return out;
}

/// (e) Random: centres and origins in [-10, 10]^3, radius log-uniform in [1e-2, 5], directions
/// uniform, a quarter of them scaled by 10^U(-3, 3) (non-unit), a quarter with a random finite
/// [t_min, t_max] window.
template <class T>
std::vector<SphereCase<T>> random_cases(std::size_t n, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 5));
    std::vector<SphereCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<double> e = rng.in_box(-10, 10);
        const Vec3<double> c = rng.in_box(-10, 10);
        const double r = rng.log_uniform(-2, std::log10(5.0));
        Vec3<double> d = rng.unit_vector();
        if (rng.below(4) == 0) d *= rng.log_uniform(-3, 3);
        SphereCase<T> k;
        k.ray.origin = round_vec<T>(e);
        k.ray.direction = round_vec<T>(d);
        if (rng.below(4) == 0) {
            const double scale = 20.0 / glm::length(d);
            const double a = rng.uniform(-scale, scale), b = rng.uniform(-scale, scale);
            k.ray.t_min = static_cast<T>(std::min(a, b));
            k.ray.t_max = static_cast<T>(std::max(a, b));
        }
        k.sphere = {round_vec<T>(c), static_cast<T>(r)};
        k.ratio = glm::length(c - e) / r;
        out.push_back(k);
    }
    return out;
}

/// (f) Degenerate and non-finite inputs: every field of a base hit case replaced in turn by NaN,
/// ±inf, ±0, the largest and smallest (subnormal) magnitudes; zero, subnormal and huge directions;
/// empty, inverted, NaN and infinite intervals; zero, negative, subnormal and huge radii; then
/// random mixtures of those specials until n cases.
template <class T>
std::vector<SphereCase<T>> degenerate(std::size_t n, std::uint64_t seed)
{
    using L = std::numeric_limits<T>;
    const T specials[] = {L::quiet_NaN(), L::infinity(), -L::infinity(), T(0), -T(0), L::max(),
                          -L::max(), L::denorm_min(), -L::denorm_min(), L::min(),
                          T(1e30f), T(-1e30f), T(1), T(-1), T(0.5)};
    SphereCase<T> base;
    base.ray.origin = {T(0.25), T(-0.5), T(-5)};
    base.ray.direction = {T(0), T(0), T(1)};
    base.sphere = {{T(0), T(0), T(0)}, T(1)};
    std::vector<SphereCase<T>> out;
    auto field = [](SphereCase<T>& k, int f) -> T& {
        switch (f) {
        case 0: case 1: case 2: return k.ray.origin[f];
        case 3: case 4: case 5: return k.ray.direction[f - 3];
        case 6: case 7: case 8: return k.sphere.center[f - 6];
        case 9: return k.sphere.radius;
        case 10: return k.ray.t_min;
        default: return k.ray.t_max;
        }
    };
    for (int f = 0; f < 12; ++f)
        for (T v : specials) {
            SphereCase<T> k = base;
            field(k, f) = v;
            out.push_back(k);
        }
    // Whole-vector specials.
    for (T v : specials) {
        SphereCase<T> k = base;
        k.ray.direction = {v, v, v};
        out.push_back(k);
        k = base;
        k.ray.origin = {v, v, v};
        k.sphere.center = {v, v, -v};
        out.push_back(k);
    }
    // Scaled copies of the base: the same geometry at extreme magnitudes (exact answer: hit).
    for (int e2 = -140; e2 <= 120; e2 += 20) {
        SphereCase<T> k = base;
        const T s = std::ldexp(T(1), e2);
        k.ray.origin *= s;
        k.sphere.center *= s;
        k.sphere.radius *= s;
        out.push_back(k);
        k.ray.direction *= std::ldexp(T(1), -e2 / 2);
        out.push_back(k);
    }
    Rng rng(sub_seed(seed, 6));
    const std::size_t ns = sizeof(specials) / sizeof(specials[0]);
    while (out.size() < n) {
        SphereCase<T> k = base;
        const int changes = 1 + int(rng.below(3));
        for (int c = 0; c < changes; ++c) field(k, int(rng.below(12))) = specials[rng.below(ns)];
        out.push_back(k);
    }
    return out;
}

/// (a) Primary rays of the SPD sphereflake view at width x height (the flake itself comes from
/// make_sphereflake). Rays are in row-major order, row 0 at the top.
template <class T>
std::vector<Ray<T>> flake_primary_rays(const View& view, int width, int height)
{
    View v = view;
    v.width = width;
    v.height = height;
    const Camera<T> cam(v);
    std::vector<Ray<T>> rays;
    rays.reserve(std::size_t(width) * std::size_t(height));
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) rays.push_back(cam.primary_ray(i, j));
    return rays;
}

} // namespace rayproof::cases
