// lib/tests/test_bezier_support.hpp — helpers of the Bézier patch tests: reference evaluation by
// Bernstein sums in long double, the teapot as accels, closest hit over a patch set, and the
// residual check of the methods' contract.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rayproof/bezier/intersect.hpp>
#include <rayproof/scene/teapot.hpp>

#include "test_support.hpp"

namespace rayproof_bezier_test {

using rayproof::BezierDiagnostics;
using rayproof::BezierPatchAccel;
using rayproof::BicubicPatch;
using rayproof::Hit;
using rayproof::Ray;
using rayproof::Vec3;
using rayproof::widen;
using rayproof_test::Rng;
using rayproof_test::test_seed;
using LD = long double;
using V3L = Vec3<long double>;

/// C(3, k) t^k (1-t)^(3-k) and its derivative, in long double.
inline LD bernstein3(int k, LD t)
{
    const LD c[4] = {1, 3, 3, 1};
    return c[k] * std::pow(t, LD(k)) * std::pow(LD(1) - t, LD(3 - k));
}
inline LD bernstein3_prime(int k, LD t)
{
    // d/dt B_k = 3 (B^2_{k-1} - B^2_k)
    const auto b2 = [](int j, LD s) -> LD {
        if (j < 0 || j > 2) return 0;
        const LD c[3] = {1, 2, 1};
        return c[j] * std::pow(s, LD(j)) * std::pow(LD(1) - s, LD(2 - j));
    };
    return 3 * (b2(k - 1, t) - b2(k, t));
}

template <class T>
V3L wide(const Vec3<T>& v)
{
    return V3L(LD(v.x), LD(v.y), LD(v.z));
}

/// Σ B_i(u) B_j(v) P_ij (which = 0), ∂/∂u (which = 1), ∂/∂v (which = 2), in long double.
template <class T>
V3L bernstein_eval(const BicubicPatch<T>& p, LD u, LD v, int which = 0)
{
    V3L s(0, 0, 0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const LD bu = which == 1 ? bernstein3_prime(i, u) : bernstein3(i, u);
            const LD bv = which == 2 ? bernstein3_prime(j, v) : bernstein3(j, v);
            s += (bu * bv) * wide(p.P[i][j]);
        }
    return s;
}

/// A uniformly random unit vector, one draw per statement (Rng::unit_vector draws three in one
/// constructor call, whose argument order GCC and clang evaluate differently).
inline Vec3<double> random_unit(Rng& rng)
{
    for (;;) {
        Vec3<double> v;
        v.x = rng.uniform(-1, 1);
        v.y = rng.uniform(-1, 1);
        v.z = rng.uniform(-1, 1);
        const double l2 = glm::dot(v, v);
        if (l2 > 1e-6 && l2 <= 1.0) return v / std::sqrt(l2);
    }
}

inline LD max_norm(const V3L& v)
{
    return std::max(std::max(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
}

/// ‖o + t·d - S(u, v)‖∞ of a hit, in long double (S by Bernstein sums: error ~1e-18 relative).
template <class T>
LD hit_residual(const Ray<T>& r, const BicubicPatch<T>& p, const Hit<T>& h)
{
    const V3L q = wide(r.origin) + LD(h.t) * wide(r.direction);
    return max_norm(q - bernstein_eval(p, LD(h.u), LD(h.v)));
}

/// A random patch: control points (a jittered grid, so it is a surface rather than a tangle)
/// with coordinates within `scale`.
template <class T>
BicubicPatch<T> random_patch(Rng& rng, double scale = 4)
{
    BicubicPatch<T> p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const double x = (i - 1.5) * scale / 2 + rng.uniform(-0.4, 0.4) * scale / 2;
            const double y = (j - 1.5) * scale / 2 + rng.uniform(-0.4, 0.4) * scale / 2;
            const double z = rng.uniform(-0.5, 0.5) * scale;
            p.P[i][j] = Vec3<T>(T(x), T(y), T(z));
        }
    return p;
}

/// The teapot's 32 patches with their accels.
template <class T>
struct TeapotScene {
    std::vector<BicubicPatch<T>> patches;
    std::vector<BezierPatchAccel<T>> accels;
    explicit TeapotScene(rayproof::TeapotOrientation o = rayproof::TeapotOrientation::as_published)
        : patches(rayproof::make_teapot<T>(o))
    {
        for (const auto& p : patches) accels.emplace_back(p);
    }
};

/// Closest hit over all patches (Hit::primitive = patch index); unresolved counts the patches
/// whose query reported BezierDiagnostics::unresolved().
template <class T, class M>
std::optional<Hit<T>> closest_hit(const Ray<T>& r, const TeapotScene<T>& s, M m, int* unresolved = nullptr)
{
    std::optional<Hit<T>> best;
    for (std::size_t k = 0; k < s.accels.size(); ++k) {
        BezierDiagnostics d;
        auto h = rayproof::intersect(r, s.accels[k], m, &d);
        if (unresolved && d.unresolved()) ++*unresolved;
        if (h && (!best || h->t < best->t)) {
            best = h;
            best->primitive = static_cast<std::uint32_t>(k);
        }
    }
    return best;
}

template <class T>
std::string describe(const Ray<T>& r)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "origin=(%a, %a, %a) dir=(%a, %a, %a) t=(%a, %a]", double(r.origin.x),
                  double(r.origin.y), double(r.origin.z), double(r.direction.x), double(r.direction.y),
                  double(r.direction.z), double(r.t_min), double(r.t_max));
    return buf;
}

/// Calls f(method) for both ray–patch methods.
template <class F>
void for_each_bezier_method(F&& f)
{
    f(rayproof::bezier_method::newton);
    f(rayproof::bezier_method::clipping);
}

} // namespace rayproof_bezier_test
