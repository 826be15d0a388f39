// tools/meshio/src/exact_predicates.hpp — exact orientation tests on doubles (internal): a
// floating-point filter with a rigorous error bound, then ExactFloat (Shewchuk's adaptive
// scheme, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates",
// DCG 1997, reduced to its first and last stages).
#pragma once

#include <cmath>

#include <rayproof/detail/exact_float.hpp>
#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/vec.hpp>

namespace rayproof::meshio::detail {

struct Point2 {
    double x = 0, y = 0;
};

/// Sign (-1, 0, +1) of (b - a) × (c - a) for finite inputs, exactly: +1 when a, b, c turn left.
///
/// Filter: with t1 = fl(fl(b.x-a.x)·fl(c.y-a.y)), t2 likewise, det = fl(t1 - t2), each t_i is
/// its exact product times (1+θ3), |θ3| <= γ3, and the subtraction adds one rounding, so
/// |det - exact| <= (u + γ3/(1-γ3))(|t1| + |t2|) <= γ5(|t1| + |t2|); an underflowing product adds
/// at most η (underflow_eta) each, the differences of doubles are exact when subnormal. Hence
/// |det| > γ5(|t1|+|t2|) + 4η decides the sign; otherwise (or on overflow) ExactFloat does.
inline int orient2d(const Point2& a, const Point2& b, const Point2& c)
{
    using rayproof::detail::ExactFloat;
    const double t1 = (b.x - a.x) * (c.y - a.y);
    const double t2 = (b.y - a.y) * (c.x - a.x);
    const double det = t1 - t2;
    const double bound = rayproof::detail::gamma<double>(5) * (std::fabs(t1) + std::fabs(t2)) +
                         4 * rayproof::detail::underflow_eta<double>();
    if (det > bound) return 1;
    if (-det > bound) return -1;
    const ExactFloat e = (ExactFloat(b.x) - ExactFloat(a.x)) * (ExactFloat(c.y) - ExactFloat(a.y)) -
                         (ExactFloat(b.y) - ExactFloat(a.y)) * (ExactFloat(c.x) - ExactFloat(a.x));
    return e.sign();
}

/// Exactly: a, b, c (finite) are collinear or coincide, i.e. (b - a) × (c - a) = 0 — all three
/// coordinate-plane projections have zero orientation.
inline bool collinear3(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c)
{
    return orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) == 0 && orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) == 0 &&
           orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x}) == 0;
}

} // namespace rayproof::meshio::detail
