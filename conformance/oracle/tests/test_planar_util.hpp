// conformance/oracle/tests/test_planar_util.hpp — helpers for the planar oracle's tests: input
// builders, a seeded generator (RAYPROOF_SEED overrides the fixed seeds), exact comparisons.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <CGAL/Gmpq.h>

#include "planar_oracle.hpp"

namespace planar_test {

using CGAL::Gmpq;
using rayproof::oracle::compare;
using rayproof::oracle::ExactRoot;
using rayproof::oracle::Faces;
using rayproof::oracle::PlanarVerdict;
using rayproof::oracle::PlaneInput;
using rayproof::oracle::Point3;
using rayproof::oracle::Precision;
using rayproof::oracle::RayInput;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr Precision f64 = Precision::float64;
constexpr Precision f32 = Precision::float32;

inline RayInput make_ray(Point3 e, Point3 d, double t_min = 0, double t_max = inf)
{
    return RayInput{{e[0], e[1], e[2]}, {d[0], d[1], d[2]}, t_min, t_max};
}

inline PlaneInput make_plane(Point3 n, double d) { return PlaneInput{{n[0], n[1], n[2]}, d}; }

inline double down(double x) { return std::nextafter(x, -inf); }
inline double up(double x) { return std::nextafter(x, inf); }

/// True iff the root is rational and exactly q.
inline bool is_exactly(const ExactRoot& r, const Gmpq& q) { return r.is_rational() && compare(r, ExactRoot(q)) == 0; }

/// The fixed seed, or $RAYPROOF_SEED when set (then combined with the fixed one).
inline std::uint64_t seed(std::uint64_t fixed)
{
    const char* s = std::getenv("RAYPROOF_SEED");
    if (s == nullptr || *s == '\0') return fixed;
    return fixed ^ (std::strtoull(s, nullptr, 10) * 0x9E3779B97F4A7C15ull);
}

/// splitmix64: small, portable, deterministic.
class Rng {
public:
    explicit Rng(std::uint64_t s) : state_(s) {}
    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1) with 53 bits.
    double uniform() { return double(next() >> 11) * 0x1p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [lo, hi].
    int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
    Point3 in_box(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    Point3 grid(int lo, int hi) { return {double(integer(lo, hi)), double(integer(lo, hi)), double(integer(lo, hi))}; }

private:
    std::uint64_t state_;
};

/// Exact point e + t·d as rationals.
inline std::array<Gmpq, 3> point_at(const RayInput& r, const Gmpq& t)
{
    return {Gmpq(r.origin[0]) + t * Gmpq(r.direction[0]), Gmpq(r.origin[1]) + t * Gmpq(r.direction[1]),
            Gmpq(r.origin[2]) + t * Gmpq(r.direction[2])};
}

inline Point3 scaled(const Point3& p, double s) { return {p[0] * s, p[1] * s, p[2] * s}; }

} // namespace planar_test
