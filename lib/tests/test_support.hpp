// lib/tests/test_support.hpp — shared helpers of the unit tests: the seed, a portable random
// source, the list of sphere methods, and exact (ExactFloat) checks of reported roots.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <rayproof/detail/exact_float.hpp>
#include <rayproof/detail/sphere_exact.hpp>
#include <rayproof/detail/sphere_query.hpp>
#include <rayproof/sphere/intersect.hpp>

namespace rayproof_test {

using rayproof::Hit;
using rayproof::Ray;
using rayproof::Sphere;
using rayproof::Vec3;
using rayproof::widen;

/// The seed of every randomised test: $RAYPROOF_SEED if set (decimal or 0x-hex), else a fixed
/// default. Tests print it with CAPTURE so a failure can be replayed.
inline std::uint64_t test_seed()
{
    constexpr std::uint64_t fallback = 20240607;
    const char* env = std::getenv("RAYPROOF_SEED");
    if (env == nullptr || *env == '\0') return fallback;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 0);
    return (end != nullptr && *end == '\0') ? static_cast<std::uint64_t>(v) : fallback;
}

/// Seeded random source independent of the standard library's distributions (only the
/// mt19937_64 engine, whose output the standard fixes, is used).
class Rng {
public:
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) : g_(mix(seed, stream)) {}
    std::uint64_t bits() { return g_(); }
    double uniform() { return double(g_() >> 11) * 0x1p-53; } // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : g_() % n; }
    int integer(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo + 1))); }
    bool coin() { return (g_() >> 63) != 0; }
    /// A point of [-1, 1)^3, coordinates drawn in x, y, z order (constructor arguments have no
    /// defined evaluation order, so they are drawn one per statement).
    Vec3<double> in_cube()
    {
        const double x = uniform(-1, 1);
        const double y = uniform(-1, 1);
        const double z = uniform(-1, 1);
        return {x, y, z};
    }
    Vec3<double> unit_vector()
    {
        for (;;) {
            const Vec3<double> v = in_cube(); // one draw per statement: the same cases on every compiler
            const double l2 = glm::dot(v, v);
            if (l2 > 1e-6 && l2 <= 1.0) return v / std::sqrt(l2);
        }
    }
    Vec3<double> in_ball(double radius)
    {
        for (;;) {
            const Vec3<double> v = in_cube();
            if (glm::dot(v, v) <= 1.0) return radius * v;
        }
    }

private:
    static std::uint64_t mix(std::uint64_t seed, std::uint64_t stream)
    {
        std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::mt19937_64 g_;
};

/// Calls f(method) for every sphere method.
template <class F>
void for_each_method(F&& f)
{
    namespace m = rayproof::sphere_method;
    f(m::naive);
    f(m::geometric);
    f(m::press);
    f(m::geometric_press);
    f(m::certified);
}

template <class T>
Vec3<T> v3(double x, double y, double z)
{
    return Vec3<T>(static_cast<T>(x), static_cast<T>(y), static_cast<T>(z));
}

template <class T>
Ray<T> ray(const Vec3<T>& o, const Vec3<T>& d, T t_min = T(0), T t_max = std::numeric_limits<T>::infinity())
{
    return Ray<T>{o, d, t_min, t_max};
}

template <class T>
Sphere<T> sphere(const Vec3<T>& c, T r)
{
    return Sphere<T>{c, r};
}

template <class T>
bool finite(T x)
{
    return std::abs(x) <= std::numeric_limits<T>::max();
}

/// The validity rules of ray.hpp / sphere/sphere.hpp, written independently of the library.
template <class T>
bool expected_valid(const Ray<T>& r, const Sphere<T>& s)
{
    const bool o = finite(r.origin.x) && finite(r.origin.y) && finite(r.origin.z);
    const bool d = finite(r.direction.x) && finite(r.direction.y) && finite(r.direction.z);
    const bool nz = !(r.direction.x == T(0) && r.direction.y == T(0) && r.direction.z == T(0));
    const bool c = finite(s.center.x) && finite(s.center.y) && finite(s.center.z);
    const bool rad = finite(s.radius) && s.radius > T(0);
    const bool interval = !std::isnan(r.t_min) && !std::isnan(r.t_max) && r.t_min < r.t_max;
    return o && d && nz && c && rad && interval;
}

/// Exact quadratic f(t) = |e + t d - c|^2 - R^2 = a t^2 - 2 b t + cc and g(t) = a t - b over the
/// given (finite) inputs, evaluated with ExactFloat.
struct ExactQuadratic {
    using X = rayproof::detail::ExactFloat;
    X a, b, cc;

    explicit ExactQuadratic(const rayproof::detail::SphereQuery<double>& q)
    {
        const X dx(q.d.x), dy(q.d.y), dz(q.d.z);
        const X px = X(q.c.x) - X(q.e.x), py = X(q.c.y) - X(q.e.y), pz = X(q.c.z) - X(q.e.z);
        const X r(q.radius);
        a = dx * dx + dy * dy + dz * dz;
        b = dx * px + dy * py + dz * pz;
        cc = px * px + py * py + pz * pz - r * r;
    }
    int disc_sign() const { return (b * b - a * cc).sign(); }
    int f(const X& t) const { return ((a * t - (b + b)) * t + cc).sign(); }
    int g(const X& t) const { return (a * t - b).sign(); }
};

/// Whether [t - err, t + err] (exact endpoints) contains the near (far = false) or far root of
/// the exact quadratic. Requires finite t and err and a non-negative exact discriminant.
template <class T>
bool encloses_root(const rayproof::detail::SphereQuery<double>& q, bool far, T t, T err)
{
    using X = rayproof::detail::ExactFloat;
    const ExactQuadratic f(q);
    if (f.disc_sign() < 0) return false;
    const X lo = X(double(t)) - X(double(err));
    const X hi = X(double(t)) + X(double(err));
    if (!far) // t- in [lo, hi]  <=>  lo <= t- (f(lo) >= 0, g(lo) <= 0) and hi >= t-
        return f.f(lo) >= 0 && f.g(lo) <= 0 && (f.f(hi) <= 0 || f.g(hi) >= 0);
    // t+ in [lo, hi]  <=>  hi >= t+ (f(hi) >= 0, g(hi) >= 0) and lo <= t+
    return f.f(hi) >= 0 && f.g(hi) >= 0 && (f.f(lo) <= 0 || f.g(lo) <= 0);
}

/// Exact outcome of a valid query (the library's stage 2, used as the reference).
template <class T>
rayproof::detail::SphereOutcome exact_outcome(const Ray<T>& r, const Sphere<T>& s)
{
    return rayproof::detail::sphere_exact_outcome(rayproof::detail::make_query<double>(r, s));
}

inline const char* outcome_name(rayproof::detail::SphereOutcome o)
{
    using O = rayproof::detail::SphereOutcome;
    switch (o) {
    case O::miss: return "miss";
    case O::hit_near: return "hit_near";
    case O::hit_far: return "hit_far";
    case O::undecided: return "undecided";
    }
    return "?";
}

/// Checks the certified hit against the exact answer: same classification and an error bound
/// that encloses the exact root. Returns false (and nothing else) on any discrepancy.
template <class T>
bool certified_hit_is_exact(const Ray<T>& r, const Sphere<T>& s, const std::optional<Hit<T>>& h)
{
    using O = rayproof::detail::SphereOutcome;
    const O o = exact_outcome(r, s);
    if (o == O::miss) return !h.has_value();
    if (!h) return false;
    if (!finite(h->t)) return false;
    if (!finite(h->t_error)) return true; // no bound claimed
    return encloses_root(rayproof::detail::make_query<double>(r, s), o == O::hit_far, h->t, h->t_error);
}

/// A random valid ray–sphere case from one of several families: generic, aimed near the
/// silhouette (grazing), origin near the surface, small-integer grid (exact ties: tangency, roots
/// on t_min/t_max), far tiny spheres, and intervals ending near a root.
template <class T>
std::pair<Ray<T>, Sphere<T>> random_case(Rng& rng)
{
    const T inf = std::numeric_limits<T>::infinity();
    const auto to = [](const Vec3<double>& v) { return Vec3<T>(v); };
    const int family = static_cast<int>(rng.below(6));
    if (family == 3) { // small-integer grid
        const auto i = [&](int lo, int hi) { return T(rng.integer(lo, hi)); };
        Vec3<T> d;
        do d = Vec3<T>(i(-2, 2), i(-2, 2), i(-2, 2)); while (d == Vec3<T>(0, 0, 0));
        const T t_min = i(-4, 3);
        const T t_max = rng.coin() ? inf : t_min + i(1, 6);
        return {Ray<T>{Vec3<T>(i(-4, 4), i(-4, 4), i(-4, 4)), d, t_min, t_max},
                Sphere<T>{Vec3<T>(i(-3, 3), i(-3, 3), i(-3, 3)), i(1, 4)}};
    }
    const Vec3<double> c = rng.in_ball(100);
    const double radius = std::pow(10.0, rng.uniform(-2, 1));
    const double dscale = std::pow(10.0, rng.uniform(-3, 3));
    Vec3<double> e, dir;
    if (family == 0) { // generic
        e = rng.in_ball(100);
        dir = rng.unit_vector();
    } else if (family == 1 || family == 4) { // aimed near the silhouette, near or far
        const double dist = radius * (family == 1 ? rng.uniform(1.5, 50) : std::pow(10.0, rng.uniform(3, 7)));
        const Vec3<double> u = rng.unit_vector();
        e = c + dist * u;
        Vec3<double> perp = glm::cross(u, rng.unit_vector());
        perp /= glm::length(perp);
        const double offset = radius * (1 + (rng.coin() ? 1 : -1) * std::pow(10.0, rng.uniform(-9, -1)));
        dir = glm::normalize(c + offset * perp - e);
    } else if (family == 2) { // origin near the surface (secondary rays)
        const Vec3<double> u = rng.unit_vector();
        e = c + radius * (1 + rng.uniform(-1e-6, 1e-6)) * u;
        dir = rng.unit_vector();
    } else { // t_max / t_min near a root of a hitting ray
        e = c + rng.unit_vector() * radius * rng.uniform(1.2, 20);
        dir = glm::normalize(c + rng.in_ball(radius * 0.9) - e);
    }
    dir *= dscale;
    Ray<T> r{to(e), to(dir), T(0), inf};
    const Sphere<T> s{to(c), T(radius)};
    if (family == 5) {
        // Approximate roots in long double; put an interval end within a few ULP of one.
        const long double a = glm::dot(Vec3<long double>(r.direction), Vec3<long double>(r.direction));
        const Vec3<long double> dp = Vec3<long double>(s.center) - Vec3<long double>(r.origin);
        const long double b = glm::dot(Vec3<long double>(r.direction), dp);
        const long double cc = glm::dot(dp, dp) - (long double)s.radius * s.radius;
        const long double disc = b * b - a * cc;
        if (disc > 0) {
            const long double root = (b + (rng.coin() ? 1 : -1) * std::sqrt(disc)) / a;
            T t = static_cast<T>(root);
            for (int k = rng.integer(-3, 3); k != 0; k += k > 0 ? -1 : 1)
                t = std::nextafter(t, k > 0 ? inf : -inf);
            if (rng.coin()) r.t_max = t;
            else r.t_min = t;
        }
    }
    return {r, s};
}

template <class T>
std::string str(const Vec3<T>& v)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "(%a, %a, %a)", double(v.x), double(v.y), double(v.z));
    return buf;
}

template <class T>
std::string describe(const Ray<T>& r, const Sphere<T>& s)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a centre=", double(r.t_min), double(r.t_max));
    std::string out = "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf + str(s.center);
    std::snprintf(buf, sizeof buf, " radius=%a", double(s.radius));
    return out + buf;
}

} // namespace rayproof_test
