// conformance/cases/rng.hpp — a portable, seedable random source for case generators.
//
// std::uniform_real_distribution is implementation-defined; the generators instead draw 53-bit
// doubles from std::mt19937_64 directly, so a seed names the same cases with any standard library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <rayproof/vec.hpp>

namespace rayproof::cases {

class Rng {
public:
    explicit Rng(std::uint64_t seed) : g_(seed) {}

    std::uint64_t bits() { return g_(); }
    /// Uniform in [0, 1).
    double uniform() { return double(g_() >> 11) * 0x1p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// 10^U(lo, hi).
    double log_uniform(double lo_exp10, double hi_exp10) { return std::pow(10.0, uniform(lo_exp10, hi_exp10)); }
    /// Integer in [0, n).
    std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : g_() % n; }
    bool coin() { return (g_() >> 63) != 0; }

    /// Uniform in the cube [lo, hi]^3, drawn x, y, z in that order (never in one constructor call:
    /// the evaluation order of function arguments is unspecified and differs between GCC and
    /// Clang, which would make a seed name different cases).
    Vec3<double> in_box(double lo, double hi)
    {
        const double x = uniform(lo, hi);
        const double y = uniform(lo, hi);
        const double z = uniform(lo, hi);
        return {x, y, z};
    }

    /// Uniform on the unit sphere (Marsaglia's rejection in the cube).
    Vec3<double> unit_vector()
    {
        for (;;) {
            const Vec3<double> v = in_box(-1, 1);
            const double l2 = glm::dot(v, v);
            if (l2 > 1e-6 && l2 <= 1.0) return v / std::sqrt(l2);
        }
    }
    /// Uniform in the ball of the given radius.
    Vec3<double> in_ball(double radius)
    {
        for (;;) {
            const Vec3<double> v = in_box(-1, 1);
            if (glm::dot(v, v) <= 1.0) return radius * v;
        }
    }

private:
    std::mt19937_64 g_;
};

/// Deterministic sub-seed for (seed, stream) so families stay independent when one changes size.
inline std::uint64_t sub_seed(std::uint64_t seed, std::uint64_t stream)
{
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace rayproof::cases
