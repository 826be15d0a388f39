// lib/tests/test_bvh_support.hpp — helpers shared by the binary and the wide BVH tests: brute-force
// closest hits, hit comparison with the tie band, the exact segment–box test, the primitives a
// structure offers, random scenes and rays, the sphereflake as icospheres.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/box/box.hpp>
#include <rayproof/detail/exact_float.hpp>
#include <rayproof/hit.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>
#include <rayproof/ray.hpp>
#include <rayproof/scene/icosphere.hpp>
#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/intersect.hpp>

#include "test_support.hpp"

namespace rayproof_bvh_test {

using namespace rayproof;
using rayproof_test::Rng;

template <class T, class M>
std::optional<Hit<T>> brute_closest(const Ray<T>& ray, const std::vector<Sphere<T>>& s, M m)
{
    std::optional<Hit<T>> best;
    for (std::size_t i = 0; i < s.size(); ++i) {
        std::optional<Hit<T>> h = intersect(ray, s[i], m);
        if (h && (!best || h->t < best->t)) {
            best = h;
            best->primitive = static_cast<std::uint32_t>(i);
        }
    }
    return best;
}

template <class T>
void require_same(const std::optional<Hit<T>>& a, const std::optional<Hit<T>>& b)
{
    REQUIRE(a.has_value() == b.has_value());
    if (a) {
        REQUIRE(a->primitive == b->primitive);
        REQUIRE(a->t == b->t);
    }
}

/// Band of an exact tie, relative to |t|: closest_hit lowers t_max to a computed t and the BVH
/// prunes against it, but a primitive with an equal or slightly smaller computed t may have its
/// exact root (and its box entry, e.g. a ray through a shared vertex at a box corner) just above
/// it — then the winner depends on the order of discovery, not on the index (see the report on
/// closest_hit's tie rule). 64 u covers the relative t error of the triangle and sphere methods
/// at such points (watertight: a few u; certified: its t_error, added).
template <class T>
constexpr double tie_band = 64 * double(std::numeric_limits<T>::epsilon()) / 2;

/// The same primitive and t, or a tie within the band (|t_a - t_b| <= tie_band |t| plus both
/// t_error where they are finite).
template <class T>
void require_same_or_tie(const std::optional<Hit<T>>& a, const std::optional<Hit<T>>& b)
{
    REQUIRE(a.has_value() == b.has_value());
    if (a && (a->primitive != b->primitive || a->t != b->t)) {
        CAPTURE(a->primitive, b->primitive, a->t, b->t, a->t_error, b->t_error);
        double band = tie_band<T> * std::max(std::abs(double(a->t)), std::abs(double(b->t)));
        if (std::isfinite(a->t_error) && std::isfinite(b->t_error)) band += double(a->t_error) + double(b->t_error);
        REQUIRE(std::abs(double(a->t) - double(b->t)) <= band);
    }
}

/// Whether the exact closed segment {o + t d : t0 <= t <= t1} (t0 = max(t_min, -max), t1 =
/// min(t_max, max), T's max) meets the closed box; infinite bounds extend forever.
template <class T>
bool exact_meets(const Ray<T>& ray, const Box<T>& box)
{
    using X = detail::ExactFloat;
    if (!is_valid(ray) || is_empty(box)) return false;
    const double big = double(std::numeric_limits<T>::max());
    struct Q { // num / den with den > 0, or unbounded
        X num, den;
        bool inf;
    };
    std::vector<Q> lower{{X(std::max(double(ray.t_min), -big)), X(1.0), false}};
    std::vector<Q> upper{{X(std::min(double(ray.t_max), big)), X(1.0), false}};
    for (int i = 0; i < 3; ++i) {
        const double o = double(ray.origin[i]), d = double(ray.direction[i]);
        const double lo = double(box.lo[i]), hi = double(box.hi[i]);
        if (d == 0) {
            if (o < lo || o > hi) return false;
            continue;
        }
        const double s = d > 0 ? 1.0 : -1.0;
        const X den(std::abs(d));
        // t at lo: (lo - o)/d; entering for d > 0, leaving for d < 0.
        const bool lo_inf = !(std::abs(lo) <= std::numeric_limits<double>::max());
        const bool hi_inf = !(std::abs(hi) <= std::numeric_limits<double>::max());
        const Q at_lo{lo_inf ? X() : (X(lo) - X(o)) * X(s), den, lo_inf};
        const Q at_hi{hi_inf ? X() : (X(hi) - X(o)) * X(s), den, hi_inf};
        if (!at_lo.inf) (d > 0 ? lower : upper).push_back(at_lo);
        if (!at_hi.inf) (d > 0 ? upper : lower).push_back(at_hi);
    }
    for (const Q& l : lower)
        for (const Q& u : upper)
            if ((l.num * u.den - u.num * l.den).sign() > 0) return false;
    return true;
}

/// The primitives traverse offers for the ray (any structure), t_max never lowered, sorted.
template <class S, class T>
std::vector<std::uint32_t> offered(const S& s, const Ray<T>& ray)
{
    std::vector<std::uint32_t> out;
    Ray<T> r = ray;
    traverse(s, r, [&](std::uint32_t i, Ray<T>&) {
        out.push_back(i);
        return false;
    });
    std::sort(out.begin(), out.end());
    return out;
}

template <class T>
std::vector<Sphere<T>> random_spheres(Rng& rng, int n)
{
    std::vector<Sphere<T>> s;
    for (int i = 0; i < n; ++i) {
        const Vec3<double> c = rng.in_cube() * 10.0;
        s.push_back({Vec3<T>(c), T(std::pow(10.0, rng.uniform(-2, 0)))});
    }
    return s;
}

template <class T>
Ray<T> random_ray(Rng& rng, double extent)
{
    const Vec3<double> o = rng.in_cube() * extent;
    const Vec3<double> d = rng.unit_vector();
    return Ray<T>{Vec3<T>(o), Vec3<T>(d), T(0), std::numeric_limits<T>::infinity()};
}

template <class T>
TriangleMesh<T> flake_mesh(int level)
{
    const SphereFlake<T> f = make_sphereflake<T>(level);
    TriangleMesh<T> m;
    for (const Sphere<T>& s : f.spheres) {
        const TriangleMesh<T> ico = make_icosphere<T>(1, s.center, s.radius);
        const auto base = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.insert(m.vertices.end(), ico.vertices.begin(), ico.vertices.end());
        for (auto t : ico.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    return m;
}

} // namespace rayproof_bvh_test
