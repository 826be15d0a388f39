// conformance/oracle/detail/oracle_internal.hpp — internals shared by the oracle's translation
// units: interval filters, exact (Gmpq) evaluation, sign algebra of x + s·sqrt(r), MPFR helpers.
// Not part of the oracle's API.
#pragma once

#include <cmath>

#include <CGAL/FPU.h>
#if defined(__SSE2__) || defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#endif
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <mpfr.h>

#include <optional>

#include "planar_oracle.hpp"
#include "sphere_oracle.hpp"

namespace rayproof::oracle::detail {

/// Interval type of the filters. Its operations are correct only while the FPU rounds upward,
/// i.e. inside an UpwardScope.
using I = CGAL::Interval_nt<false>;

#if defined(__SSE2__) || defined(__x86_64__) || defined(_M_X64)
/// Sets the SSE control register for the scope and restores the caller's on exit. Unlike
/// CGAL::Protect_FPU_rounding (which only changes the rounding bits) it also clears
/// flush-to-zero and denormals-are-zero, which would void the enclosures for subnormal values.
class FpuScope {
public:
    explicit FpuScope(unsigned rounding) noexcept : saved_(_mm_getcsr()) { _mm_setcsr(0x1F80u | rounding); }
    ~FpuScope() { _mm_setcsr(saved_); }
    FpuScope(const FpuScope&) = delete;
    FpuScope& operator=(const FpuScope&) = delete;

private:
    unsigned saved_;
};
/// Upward rounding, all exceptions masked, gradual underflow: what Interval_nt<false> needs.
struct UpwardScope : FpuScope {
    UpwardScope() noexcept : FpuScope(_MM_ROUND_UP) {}
};
/// Round to nearest with gradual underflow: opened at every API entry point (so the caller's
/// FP environment is never used) and around exact work inside an UpwardScope.
struct NearestScope : FpuScope {
    NearestScope() noexcept : FpuScope(_MM_ROUND_NEAREST) {}
};
#else
struct UpwardScope : CGAL::Protect_FPU_rounding<true> {
    UpwardScope() : CGAL::Protect_FPU_rounding<true>(CGAL_FE_UPWARD) {}
};
struct NearestScope : CGAL::Protect_FPU_rounding<true> {
    NearestScope() : CGAL::Protect_FPU_rounding<true>(CGAL_FE_TONEAREST) {}
};
#endif

/// Marker for "sign not certain" returned by certain_sign.
constexpr int uncertain = 2;

/// The sign of every real in x (-1, 0, +1) when the enclosure proves it, else `uncertain`.
/// An interval with a NaN bound (possible after 0·inf or inf - inf on overflow) is uncertain;
/// infinite bounds produced by upward/downward rounding of an overflow remain valid bounds.
inline int certain_sign(const I& x) noexcept
{
    const double lo = x.inf(), hi = x.sup();
    if (std::isnan(lo) || std::isnan(hi)) return uncertain;
    if (lo > 0) return 1;
    if (hi < 0) return -1;
    if (lo == 0 && hi == 0) return 0;
    return uncertain;
}

inline int sgn(const CGAL::Gmpq& q) noexcept { return mpq_sgn(q.mpq()); }

/// Exact sign of p + s·sqrt(r) for rationals p, r >= 0 and s in {-1, 0, +1}: when the two terms
/// have opposite signs, sign = sign(p)·sign(p² - r) (compare squares of magnitudes).
inline int sign_sum_sqrt(const CGAL::Gmpq& p, int s, const CGAL::Gmpq& r)
{
    const int sp = sgn(p);
    if (s == 0 || sgn(r) == 0) return sp;
    if (sp == 0 || sp == s) return s;
    return sp * sgn(p * p - r);
}

/// 2^k as a rational, exactly.
inline CGAL::Gmpq pow2(long k)
{
    CGAL::Gmpq q(1);
    if (k >= 0) mpq_mul_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(k));
    else mpq_div_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(-k));
    return q;
}

/// RAII mpfr_t of a given precision.
class Mpfr {
public:
    explicit Mpfr(mpfr_prec_t bits) { mpfr_init2(v_, bits); }
    ~Mpfr() { mpfr_clear(v_); }
    Mpfr(const Mpfr&) = delete;
    Mpfr& operator=(const Mpfr&) = delete;
    mpfr_ptr get() noexcept { return v_; }

private:
    mpfr_t v_;
};

/// Working precision of the MPFR evaluations.
constexpr mpfr_prec_t mpfr_bits = 256;

/// out = |p + s·sqrt(r)| (r >= 0) at out's precision P, without cancellation: when the terms
/// have opposite signs it evaluates |p² - r| / (|p| + sqrt(r)) with an exact numerator.
/// Relative error below 2^(3 - P) (at most five correctly rounded operations on positive
/// operands, each adding at most 2^-P relative). Exactly 0 iff the value is 0.
void abs_sum_sqrt(mpfr_ptr out, const CGAL::Gmpq& p, int s, const CGAL::Gmpq& r);

/// Exact sign of root - q.
int compare_q(const ExactRoot& root, const CGAL::Gmpq& q);

/// Exact quantities of a valid query built from the exact input doubles:
/// a = d·d, b = d·(c - e), cc = |c - e|² - R², D = b² - a·cc.
class ExactQuery {
public:
    ExactQuery(const double e[3], const double d[3], const double c[3], double radius);
    /// Exact sign of D.
    int sign_disc() const { return sgn(disc()); }
    /// Exact sign of f(t) = a t² - 2 b t + cc (finite t).
    int sign_f(double t) const;
    /// Exact sign of g(t) = a t - b (half the slope of f).
    int sign_g(double t) const;
    /// The exact near (b - sqrt(D))/a or far (b + sqrt(D))/a root; requires D >= 0.
    ExactRoot root(Verdict which) const;

private:
    CGAL::Gmpq a_, b_, cc_;
    mutable CGAL::Gmpq disc_;
    mutable bool have_disc_ = false;
    const CGAL::Gmpq& disc() const;
};

/// Interval enclosures of one sphere's quantities for one ray (construct inside UpwardScope).
/// D uses the cross-product form a R² - |d × Δ|² and f(t) the form |t d - Δ|² - R² (both equal
/// to the expanded polynomials as reals, but with far smaller enclosures near tangency and near
/// roots); g(t) = a t - b.
struct IntervalQuery {
    I dp[3]; // Δ = c - e
    I a, b, rr, disc;

    IntervalQuery(const double e[3], const double d[3], const I& a_dd, const double c[3], double radius)
        : a(a_dd)
    {
        for (int k = 0; k < 3; ++k) dp[k] = I(c[k]) - I(e[k]);
        const I w0 = I(d[1]) * dp[2] - I(d[2]) * dp[1];
        const I w1 = I(d[2]) * dp[0] - I(d[0]) * dp[2];
        const I w2 = I(d[0]) * dp[1] - I(d[1]) * dp[0];
        rr = CGAL::square(I(radius));
        disc = a * rr - (CGAL::square(w0) + CGAL::square(w1) + CGAL::square(w2));
        b = I(d[0]) * dp[0] + I(d[1]) * dp[1] + I(d[2]) * dp[2];
    }
    I f(const double d[3], double t) const
    {
        const I ti(t);
        I s = CGAL::square(ti * I(d[0]) - dp[0]);
        s += CGAL::square(ti * I(d[1]) - dp[1]);
        s += CGAL::square(ti * I(d[2]) - dp[2]);
        return s - rr;
    }
    I g(double t) const { return a * I(t) - b; }
    /// Enclosure of the near (sign -1) or far (+1) root, valid when D >= 0 holds exactly.
    I root(int sign) const;
};

/// a = d·d in intervals (inside UpwardScope).
inline I interval_dd(const double d[3])
{
    return CGAL::square(I(d[0])) + CGAL::square(I(d[1])) + CGAL::square(I(d[2]));
}

/// The five interval signs a verdict depends on.
struct FilterSigns {
    int disc = uncertain, f0 = uncertain, g0 = uncertain, f1 = uncertain, g1 = uncertain;
};

/// Interval signs of D, f(t0), g(t0), f(t1), g(t1) (inside UpwardScope). When D is certainly
/// negative the others are left uncertain (they are not needed).
inline FilterSigns filter_signs(const IntervalQuery& q, const double d[3], double t0, double t1)
{
    FilterSigns s;
    s.disc = certain_sign(q.disc);
    if (s.disc < 0) return s;
    s.f0 = certain_sign(q.f(d, t0));
    s.g0 = certain_sign(q.g(t0));
    s.f1 = certain_sign(q.f(d, t1));
    s.g1 = certain_sign(q.g(t1));
    return s;
}

/// The first root in (t0, t1] (t0 < t1 finite, f convex with roots r1 <= r2 when D >= 0) from
/// the signs alone; `sign(k)` returns the exact sign of quantity k (0 = D, 1 = f(t0),
/// 2 = g(t0), 3 = f(t1), 4 = g(t1)) and is asked only for what the decision needs:
///   f(t0) < 0: r1 < t0 < r2, so the far root is first, and it is in the interval iff f(t1) >= 0;
///   f(t0) = 0: t0 is a root, excluded; if g(t0) < 0 it is r1 < r2 (the far root is next,
///              in iff f(t1) >= 0), else t0 is r2 or the double root: miss;
///   f(t0) > 0: t0 is outside [r1, r2]; g(t0) >= 0 puts it at or past the vertex b/a, hence past
///              r2: miss; g(t0) < 0 puts it before r1, and then (D >= 0 needed) r1 <= t1 iff
///              f(t1) <= 0 (t1 in [r1, r2]) or g(t1) >= 0 (t1 at or past the vertex >= r1).
template <class SignOf>
Verdict decide(SignOf&& sign)
{
    const int fm = sign(1);
    if (fm < 0) return sign(3) >= 0 ? Verdict::hit_far : Verdict::miss;
    const int gm = sign(2);
    if (fm == 0) return (gm < 0 && sign(3) >= 0) ? Verdict::hit_far : Verdict::miss;
    if (gm >= 0) return Verdict::miss;
    if (sign(0) < 0) return Verdict::miss;
    return (sign(4) >= 0 || sign(3) <= 0) ? Verdict::hit_near : Verdict::miss;
}

/// Largest finite value of the case's precision.
inline double max_of(Precision p) noexcept
{
    return p == Precision::float32 ? 3.4028234663852886e38 : 1.7976931348623157e308;
}

/// True iff every input value is finite and no infinite-allowed value is NaN (rule "validity"
/// for the ray part): finite origin and direction, non-zero direction, t_min < t_max.
bool ray_is_valid(const double e[3], const double d[3], double t_min, double t_max) noexcept;
/// Finite centre, finite radius > 0.
bool sphere_is_valid(const double c[3], double radius) noexcept;
/// Throws std::invalid_argument if precision is float32 and a non-NaN value is not a float.
void check_precision(const double* values, int n, Precision precision);

// ==== planar shapes (planar_*.cpp) ============================================================

/// Exact ring of the planar predicates: sums and products of doubles, exactly. CGAL::Mpzf
/// (binary floating point with an exact arbitrary-length significand, small values without
/// heap allocation) where CGAL provides it, CGAL::Gmpq otherwise.
#ifdef CGAL_HAS_MPZF
using Ring = CGAL::Mpzf;
#else
using Ring = CGAL::Gmpq;
#endif

/// Exact sign of a ring value (-1, 0, +1).
inline int ring_sign(const Ring& x) { return static_cast<int>(CGAL::sign(x)); }
/// The ring value as a rational, exactly.
inline CGAL::Gmpq to_gmpq(const Ring& x) { return static_cast<CGAL::Gmpq>(x); }
/// Rigorous enclosure of a ring value (call inside a NearestScope).
inline I ring_interval(const Ring& x)
{
    const std::pair<double, double> p = CGAL::to_interval(x);
    return I(p.first, p.second);
}

/// Upward-rounded a - b and a / b (inside an UpwardScope). The operands and the result pass
/// through CGAL::IA_opacify, so no rewrite that is valid only under round-to-nearest (such as
/// -(x / y) -> (-x) / y) can change the rounding direction.
inline double sub_up(double a, double b) { return CGAL::IA_opacify(CGAL::IA_opacify(a) - CGAL::IA_opacify(b)); }
inline double div_up(double a, double b) { return CGAL::IA_opacify(CGAL::IA_opacify(a) / CGAL::IA_opacify(b)); }

/// +1 when every value of x is > t, -1 when every value is <= t, 0 when undecided (NaN bounds
/// included): the filter of "t in (t0, ...": x > t0" and "x <= t1".
inline int above(const I& x, double t) noexcept
{
    const double lo = x.inf(), hi = x.sup();
    if (std::isnan(lo) || std::isnan(hi)) return 0;
    if (lo > t) return 1;
    if (hi <= t) return -1;
    return 0;
}

/// The clamped interval of a ray (rules "ray" of planar_oracle.hpp); no precision check.
enum class RayState { invalid, empty, ok };
RayState clamp_ray(const RayInput& ray, Precision precision, double& t0, double& t1) noexcept;
/// check_precision over the ray's eight values.
void check_ray_precision(const RayInput& ray, Precision precision);

/// Exact ray–triangle quantities for triangle (a, b, c) (three doubles each) relative to the
/// origin e: w0 = d·((b-e)×(c-e)), w1 = d·((c-e)×(a-e)), w2 = d·((a-e)×(b-e)), S = w0+w1+w2 = d·N
/// and T = det[a-e, b-e, c-e] = N·(a - e); the plane is met at t = T/S with barycentric weights
/// (w0, w1, w2)/S. Build in a NearestScope.
struct TriangleExact {
    Ring w[3];
    Ring s;
    Ring t_num;
    TriangleExact(const double e[3], const double d[3], const double* a, const double* b, const double* c);
    /// Exact sign of t - x, t = T/S (requires S != 0).
    int compare_t(double x) const;
};

/// The contribution of triangle (a, b, c) to the local crossing degree of a surface at a point
/// the ray meets: the orientation sign (sign S, -1 for a front face d·N < 0) if a symbolically
/// perturbed copy of the ray — origin e + εw_1 + ε²w_2 + ε³w_3 for ε -> 0+, fixed generic w_k
/// (Edelsbrunner & Mücke, "Simulation of Simplicity", ACM TOG 1990) — meets the triangle's
/// interior, else 0. Each edge function under the perturbation is w_i - Σ ε^k det(d, w_k, edge_i)
/// (the perturbation is linear: δ×δ = 0), so its sign is the first non-zero coefficient; an edge
/// parallel to d (all zero) makes the triangle edge-on (S = 0): no contribution. Exact (Ring).
/// Summed over every triangle containing the contact point this is the winding number of the
/// surface around the ray there: ±1 where the ray passes through (a face, an edge between two
/// consistently seen faces, a vertex whose fan winds once around the ray), 0 where it only
/// touches (a silhouette edge or vertex seen from outside). Build in a NearestScope.
int perturbed_crossing(const double e[3], const double d[3], const double* a, const double* b, const double* c);

/// Interval enclosures of the same quantities (construct inside an UpwardScope).
struct TriangleIntervals {
    I rel[3][3]; // a - e, b - e, c - e
    I bc[3];     // (b - e) × (c - e)
    I w[3];
    I s;
    TriangleIntervals(const double e[3], const double d[3], const double* a, const double* b, const double* c);
    /// Enclosure of T = (a - e)·((b - e)×(c - e)).
    I t_num() const { return rel[0][0] * bc[0] + rel[0][1] * bc[1] + rel[0][2] * bc[2]; }
};

/// Result of the filtered exact triangle test.
struct TriangleTest {
    enum Kind { miss, hit, parallel } kind = miss; ///< parallel: S == 0 exactly
    bool coplanar = false;   ///< parallel with w0 = w1 = w2 = 0 (line in the plane, or N == 0)
    int sigma = 0;           ///< sign of S (hits)
    int s_sign = uncertain;  ///< exact sign of S when it was decided (always for hits and parallel)
    double t_lo = 0, t_hi = 0; ///< rigorous enclosure of t (hits)
};

/// Classifies the closed triangle (a, b, c) against the ray on (t0, t1] (finite t0 < t1) exactly:
/// hit iff w0, w1, w2 are all >= 0 or all <= 0, not all 0, and T/S in (t0, t1]. `parallel` is
/// reported only when S == 0 is known exactly (w's not all of one sign gives `miss` without
/// deciding S). Call inside an UpwardScope; exact work (filling `exact` on first need) runs in a
/// NearestScope.
TriangleTest test_triangle(const double e[3], const double d[3], const double* a, const double* b,
                           const double* c, double t0, double t1, std::optional<TriangleExact>& exact);

/// Exact coplanar contact: for a non-degenerate triangle whose plane contains the line (all w
/// zero), true iff the segment (t0, t1] meets the closed triangle. Rationals; call in a
/// NearestScope.
bool coplanar_segment_meets(const double e[3], const double d[3], const double* a, const double* b,
                            const double* c, double t0, double t1);

/// Exact: N = (b - a) × (c - a) == 0 (collinear or coincident vertices). Any scope.
bool triangle_degenerate(const double* a, const double* b, const double* c);

} // namespace rayproof::oracle::detail
