// conformance/oracle/sphere_oracle.hpp — the exact oracle for ray–sphere queries.
//
// An implementation independent of lib/: every decision is exact (CGAL::Interval_nt filters
// under CGAL::Protect_FPU_rounding, falling back to CGAL::Gmpq), every reported number states
// its error. The semantics are those declared by rayproof (ray.hpp, sphere/sphere.hpp):
//
//   validity  NaN anywhere, an infinite component of origin, direction or centre, an infinite
//             radius, a zero direction, radius <= 0 (incl. -0) or !(t_min < t_max): invalid
//             (the expected answer is a miss). Infinite t_min / t_max are allowed.
//   clamp     t_min' = max(t_min, -maxT), t_max' = min(t_max, maxT), maxT = largest finite T
//             (FLT_MAX for float32 cases, DBL_MAX for float64 cases).
//   hit       the exact real roots of |e + t d - c|^2 = R^2 contain one in (t_min', t_max'];
//             a double root (tangent ray) counts; the reported root is the first root in that
//             half-open interval: "near" = (b - sqrt(D))/a, "far" = (b + sqrt(D))/a with
//             a = d·d, b = d·(c - e), cc = |c - e|^2 - R^2, D = b^2 - a·cc.
// Directions need not be unit length; t is in the ray's own parametrisation.
//
// Floating-point environment: each function sets its own SSE control register for its interval
// filters (upward rounding, gradual underflow) and exact parts (round to nearest) and restores
// the caller's on return, so a caller's rounding mode or FTZ/DAZ setting changes no result.
// Functions are reentrant; distinct objects may be used from several threads at once (ExactRoot
// copies share storage through CGAL's atomic reference count).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CGAL/Gmpq.h>

namespace rayproof::oracle {

/// The floating-point type T a case was generated in (its values are passed exactly as double).
enum class Precision { float32, float64 };

/// One ray–sphere case: exact values of precision T (float values widened to double exactly).
struct SphereInput {
    double origin[3];
    double direction[3];
    double center[3];
    double radius;
    double t_min;
    double t_max;
};

/// Exact answer class: invalid input (expected: miss), valid miss, or a hit whose first root in
/// (t_min', t_max'] is the smaller (near) or larger (far) root.
enum class Verdict { invalid, miss, hit_near, hit_far };

/// An exact real number x + s·sqrt(r) with rationals x, r >= 0 and s in {-1, 0, +1}; this is
/// the spec's (p + q·sqrt(D))/a with x = p/a and r = q²D/a². Invariant: s == 0 exactly when
/// the number is rational (r is then 0); a perfect-square radicand is always folded into x, so
/// s != 0 implies the value is irrational. Copying is cheap (CGAL::Gmpq is reference counted).
/// Every instance carries a rigorous double enclosure lower() <= value <= upper().
class ExactRoot {
public:
    /// Zero.
    ExactRoot();
    /// The rational q, exactly.
    explicit ExactRoot(const CGAL::Gmpq& q);
    /// The finite double x, exactly. Throws std::invalid_argument for inf/NaN.
    explicit ExactRoot(double x);
    /// x + s·sqrt(r) exactly (s in {-1,0,+1}, r >= 0; throws std::invalid_argument otherwise).
    /// A perfect-square r (numerator and denominator squares) is folded into the rational part.
    static ExactRoot quadratic(const CGAL::Gmpq& x, int s, const CGAL::Gmpq& r);

    /// True iff the value is rational (then value == rational_part()).
    bool is_rational() const noexcept { return s_ == 0; }
    const CGAL::Gmpq& rational_part() const noexcept { return x_; }
    const CGAL::Gmpq& radicand() const noexcept { return r_; }
    int sqrt_sign() const noexcept { return s_; }
    /// Rigorous enclosure: lower() <= value <= upper() (doubles, possibly ±inf for huge values).
    double lower() const noexcept { return lo_; }
    double upper() const noexcept { return hi_; }
    /// Exact sign of the value (-1, 0, +1).
    int sign() const;

private:
    CGAL::Gmpq x_, r_;
    int s_ = 0;
    double lo_ = 0, hi_ = 0;
    void enclose();
};

/// Exact three-way comparison of the values of a and b: -1 (a < b), 0 (equal), +1 (a > b).
int compare(const ExactRoot& a, const ExactRoot& b);
/// Exact three-way comparison of a root with the exact value of the double b (±inf compare as
/// below/above every root). Throws std::invalid_argument for a NaN b.
int compare(const ExactRoot& a, double b);

/// The value rounded to the nearest double, ties to even (IEEE 754 roundTiesToEven, overflow to
/// ±inf exactly when |value| >= DBL_MAX + ulp(DBL_MAX)/2). Exact: the result is verified
/// against the exact midpoints of its neighbours.
double to_double(const ExactRoot& root);
/// The value rounded to the nearest float, ties to even (same guarantee as to_double, in float).
float to_float(const ExactRoot& root);

/// |candidate - root| / ulp_T(root), where ulp_T(x) = 2^(floor(log2|x|) - p + 1) for |x| >= the
/// smallest normal of T (p = 24 / 53) and denorm_min of T below it (and at 0).
/// Guarantees: floor(log2|root|) is decided exactly; the result is 0 iff candidate == root
/// exactly; otherwise its relative error is below 2^-52 (the exact quotient is rounded to double
/// once, after an MPFR evaluation at 256 bits with relative error below 2^-253, computed
/// without cancellation; for results below 2^-1022 the error is at most 2^-1074 absolute).
/// Overflow gives +inf. A non-finite candidate (inf, NaN) gives +inf.
double ulp_error(const ExactRoot& root, double candidate, Precision precision);

/// Exact predicate |candidate - root| <= bound. bound = +inf gives true for any non-NaN
/// candidate; a NaN candidate or bound, a negative bound, or an infinite candidate with a finite
/// bound give false.
bool within(const ExactRoot& root, double candidate, double bound);

/// Human-readable exact form plus a 30-digit approximation, for diagnostics.
std::string describe(const ExactRoot& root);

/// The exact answer for one case. `root` is meaningful only for hit_near / hit_far (else 0).
struct SphereAnswer {
    Verdict verdict = Verdict::invalid;
    ExactRoot root;
};

/// True iff the case is valid (rule "validity" above; exact, no rounding involved).
bool is_valid(const SphereInput& in);

/// The exact verdict without building the root. Exact: it rests on the signs of D, f(t_min'),
/// g(t_min'), f(t_max'), g(t_max') (f(t) = a t² - 2 b t + cc, g(t) = a t - b), each taken from
/// an Interval_nt enclosure when that proves it and from Gmpq otherwise (tangency, t_min' or
/// t_max' within rounding of a root, origins on the surface, over- or underflow).
/// Throws std::invalid_argument for a float32 case whose non-NaN values are not floats.
Verdict classify(const SphereInput& in, Precision precision);

/// The exact verdict (as classify) and, for hits, the exact first root (b ∓ sqrt(D))/a.
SphereAnswer solve(const SphereInput& in, Precision precision);

/// Spheres for closest(): centres (cx, cy, cz) and radii r, all the same length. subtree_end is
/// optional: empty means brute force; otherwise spheres are in depth-first preorder and the
/// descendants of sphere i are exactly [i + 1, subtree_end[i]). Invalid spheres (non-finite
/// values, radius <= 0) are never hit.
struct SphereSet {
    std::vector<double> cx, cy, cz, r;
    std::vector<std::uint32_t> subtree_end;
};

/// A SphereSet validated once, with rigorous bounding balls for its hierarchy: for each i with
/// descendants, bound_radius(i) >= |c_j - c_i| + r_j for every valid j in [i, subtree_end[i])
/// (interval arithmetic, upward rounded; +inf when sphere i itself is invalid or on overflow).
/// Build it once per scene: construction is O(n · depth).
class SphereIndex {
public:
    /// Throws std::invalid_argument when the vector sizes differ or subtree_end is not a
    /// properly nested preorder (i < subtree_end[i] <= n, children's ranges inside parents').
    explicit SphereIndex(SphereSet set);
    const SphereSet& set() const noexcept { return set_; }
    std::size_t size() const noexcept { return set_.r.size(); }
    bool has_hierarchy() const noexcept { return !set_.subtree_end.empty(); }
    /// Upper bound of the containing-ball radius of the subtree of i when i has descendants;
    /// +inf for leaves, without a hierarchy, and when no valid bound exists.
    double bound_radius(std::size_t i) const noexcept { return bound_[i]; }

private:
    SphereSet set_;
    std::vector<double> bound_;
};

/// Exact closest hit over a set of spheres for one ray.
struct ClosestAnswer {
    int index = -1;     ///< the winning sphere, -1 when nothing is hit or the ray is invalid
    ExactRoot root;     ///< its exact first root in (t_min', t_max'] (0 when index == -1)
    bool tie = false;   ///< another sphere's first root is exactly equal to root
};

/// The sphere whose first root in (t_min', t_max'] is smallest, lowest index on exact ties (then
/// tie = true). Exact: subtrees are pruned only when the closed segment [t_min', t] (t an upper
/// bound of the best root so far, or t_max') is proven disjoint from their bounding ball by
/// Interval_nt arithmetic; roots are compared through rigorous enclosures, exactly when those
/// overlap. The ray follows the validity rules of SphereInput (invalid ray: index -1). Sphere
/// values are used exactly as given; `precision` selects the clamp of t_min / t_max and, for
/// float32, requires the ray's non-NaN values to be floats (else std::invalid_argument).
ClosestAnswer closest(const double origin[3], const double direction[3], double t_min, double t_max,
                      const SphereIndex& spheres, Precision precision);

/// Convenience overload: builds a SphereIndex first (O(n · depth) per call; prefer the other).
ClosestAnswer closest(const double origin[3], const double direction[3], double t_min, double t_max,
                      const SphereSet& spheres, Precision precision);

} // namespace rayproof::oracle
