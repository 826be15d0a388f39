// conformance/oracle/tests/oracle_test_util.hpp — helpers for the oracle's tests: building
// inputs (library headers may be used here to BUILD inputs, never to compute answers) and an
// independent slow reference for the verdict.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <CGAL/Gmpq.h>

#include <rayproof/sphere/sphere.hpp>

#include "sphere_oracle.hpp"

namespace oracle_test {

using rayproof::oracle::ExactRoot;
using rayproof::oracle::Precision;
using rayproof::oracle::SphereInput;
using rayproof::oracle::Verdict;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();

using V3 = std::array<double, 3>;

inline SphereInput make_input(V3 e, V3 d, V3 c, double radius, double t_min = 0, double t_max = inf)
{
    return SphereInput{{e[0], e[1], e[2]}, {d[0], d[1], d[2]}, {c[0], c[1], c[2]}, radius, t_min, t_max};
}

template <class T>
SphereInput from_case(const rayproof::Ray<T>& ray, const rayproof::Sphere<T>& s)
{
    return SphereInput{{double(ray.origin.x), double(ray.origin.y), double(ray.origin.z)},
                       {double(ray.direction.x), double(ray.direction.y), double(ray.direction.z)},
                       {double(s.center.x), double(s.center.y), double(s.center.z)},
                       double(s.radius),
                       double(ray.t_min),
                       double(ray.t_max)};
}

/// x rounded to T and widened back. Out of line on purpose: GCC 12.2 at -O2 SLP-vectorizes an
/// adjacent pair double(float(x)), double(float(y)) into packed double arithmetic and drops the
/// rounding to float (wrong code, reproducible without any of this project's code).
template <class T>
[[gnu::noinline]] double rounded(double x)
{
    return double(static_cast<T>(x));
}

inline double down(double x) { return std::nextafter(x, -inf); }
inline double up(double x) { return std::nextafter(x, inf); }

/// Slow reference with a different logic from the oracle's sign decision: build both exact
/// roots from a, b, D (Gmpq, written out here) and locate them against the clamped interval
/// with compare(). Valid inputs only.
struct Reference {
    Verdict verdict = Verdict::miss;
    ExactRoot root;
};

inline Reference reference(const SphereInput& in, Precision p)
{
    using Q = CGAL::Gmpq;
    Q a(0), b(0), cc(0);
    for (int k = 0; k < 3; ++k) {
        const Q dk(in.direction[k]), pk = Q(in.center[k]) - Q(in.origin[k]);
        a += dk * dk;
        b += dk * pk;
        cc += pk * pk;
    }
    cc -= Q(in.radius) * Q(in.radius);
    const Q disc = b * b - a * cc;
    Reference out;
    if (disc < Q(0)) return out;
    const double big = p == Precision::float32 ? double(std::numeric_limits<float>::max())
                                               : std::numeric_limits<double>::max();
    const double t0 = std::max(in.t_min, -big), t1 = std::min(in.t_max, big);
    if (!(t0 < t1)) return out;
    const ExactRoot near = ExactRoot::quadratic(b / a, -1, disc / (a * a));
    const ExactRoot far = ExactRoot::quadratic(b / a, 1, disc / (a * a));
    if (compare(near, t0) > 0 && compare(near, t1) <= 0) {
        out.verdict = Verdict::hit_near;
        out.root = near;
    } else if (compare(far, t0) > 0 && compare(far, t1) <= 0) {
        out.verdict = Verdict::hit_far;
        out.root = far;
    }
    return out;
}

} // namespace oracle_test
