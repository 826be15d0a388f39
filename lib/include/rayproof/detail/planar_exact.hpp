// rayproof/detail/planar_exact.hpp — the exact stage of the certified planar methods: the
// ray–plane terms N = -(D + n·e), M = n·d and the crossing-test predicates for the exact hit point
// q = e + (N/M) d, all as signs of polynomials in the inputs, evaluated with ExactFloat
// (Shewchuk's adaptive scheme: reached only where the floating-point filter cannot decide).
//
// Nothing is divided: with s = sign(M) (non-zero for a hit),
//   t > t_min   <=>  s·(N - t_min M) > 0,        t <= t_max  <=>  s·(t_max M - N) >= 0,
//   v_y > q_y   <=>  s·Y_v > 0,                  Y_v = M (v_y - e_y) - N d_y  (= M (v_y - q_y)),
//   (and sign(v_y - q_y) = s·sign(Y_v): the closed edge rule's extent test),
//   orient(a, b, q) = (b_x - a_x)(q_y - a_y) - (b_y - a_y)(q_x - a_x)  has the sign of  s·E_ab,
//   E_ab = X_a (b_y - a_y) - Y_a (b_x - a_x),    X_a = M (a_x - e_x) - N d_x  (E_ab = M·orient).
// ExactFloat allocates beyond 512-bit magnitudes, so these routines may throw std::bad_alloc;
// the certified methods catch it (and report a miss: nothing could be proven).
#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

#include "rayproof/detail/exact_float.hpp"
#include "rayproof/detail/planar_filter.hpp"

namespace rayproof::detail {

/// Exact N, M of one ray–plane query, computed on first use (the filter usually decides alone).
class ExactPlane {
public:
    using X = ExactFloat;

    /// The query: origin, direction and plane in double (float and double convert exactly).
    ExactPlane(const Vec3<double>& e, const Vec3<double>& d, const Vec3<double>& n, double dd) noexcept
        : e_(e), d_(d), n_(n), dd_(dd)
    {
    }

    template <class T>
    static ExactPlane of(const Ray<T>& ray, const Plane<T>& plane) noexcept
    {
        return ExactPlane(widen<double>(ray.origin), widen<double>(ray.direction), widen<double>(plane.normal),
                          static_cast<double>(plane.d));
    }

    const X& num() { return terms().num; }
    const X& den() { return terms().den; }
    /// Exact sign of M = n·d: 0 parallel, -1 front face, +1 back face.
    int side() { return terms().den.sign(); }

    /// Whether N/M lies in (t_min, t_max] (M != 0 required; bounds finite).
    bool in_interval(double t_min, double t_max)
    {
        const int s = side();
        const Terms& k = terms();
        const X lo = k.num - X(t_min) * k.den;
        const X hi = X(t_max) * k.den - k.num;
        return s * lo.sign() > 0 && s * hi.sign() >= 0;
    }

    /// Enclosure of t = N/M in W from the exact terms: each rounded with relative error <= 3u
    /// (ExactFloat::to), then quotient_enclosure: |t - t_exact| <= about 10u|t|. N = 0 gives t = 0
    /// exactly. +inf error if N or M leave W's range (only where W has no wider exponent than
    /// double's inputs need: see certified.hpp).
    template <class W>
    Enclosure<W> quotient()
    {
        if (num().sign() == 0) return {W(0), W(0)};
        W e_n, e_m;
        const W n = num().to<W>(e_n), m = den().to<W>(e_m);
        return quotient_enclosure(n, e_n, m, e_m);
    }

    /// Whether v_y > q_y for the exact hit point's coordinate `axis` (M != 0 required).
    bool above(double v_y, int axis)
    {
        return position(v_y, axis) > 0;
    }

    /// Exact sign of v - q_axis for the exact hit point's coordinate `axis` (M != 0 required):
    /// sign(M (v - q_axis)) · sign(M).
    int position(double v, int axis)
    {
        return side() * y_term(v, axis).sign();
    }

    /// Sign of orient(a, b, q) in the projection (x = axis_x, y = axis_y), q the exact hit point.
    int orient_sign(double a_x, double a_y, double b_x, double b_y, int axis_x, int axis_y)
    {
        const X xa = y_term(a_x, axis_x), ya = y_term(a_y, axis_y);
        const X e = xa * (X(b_y) - X(a_y)) - ya * (X(b_x) - X(a_x));
        return side() * e.sign();
    }

private:
    Vec3<double> e_, d_, n_;
    double dd_;
    struct Terms {
        X num, den;
    };
    std::optional<Terms> terms_; // not constructed until needed (no limb zeroing on the fast path)

    const Terms& terms()
    {
        if (!terms_) {
            const X nx(n_.x), ny(n_.y), nz(n_.z);
            X den = nx * X(d_.x) + ny * X(d_.y) + nz * X(d_.z);
            X num = -(X(dd_) + nx * X(e_.x) + ny * X(e_.y) + nz * X(e_.z));
            terms_.emplace(Terms{std::move(num), std::move(den)});
        }
        return *terms_;
    }

    // M (v - e_axis) - N d_axis  (= M (v - q_axis)).
    X y_term(double v, int axis)
    {
        const Terms& k = terms();
        return k.den * (X(v) - X(e_[axis])) - k.num * X(d_[axis]);
    }
};

/// Exact comparison of the plane parameters t_a = N_a/M_a and t_b = N_b/M_b of one ray against
/// two planes (both M non-zero): -1 if t_a < t_b, 0 if equal, +1 if t_a > t_b.
/// sign(t_a - t_b) = sign(N_a M_b - N_b M_a)·sign(M_a)·sign(M_b).
inline int compare_plane_parameters(ExactPlane& a, ExactPlane& b)
{
    const ExactFloat diff = a.num() * b.den() - b.num() * a.den();
    return diff.sign() * a.side() * b.side();
}

} // namespace rayproof::detail
