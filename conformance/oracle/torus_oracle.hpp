// conformance/oracle/torus_oracle.hpp — the certified oracle for ray–torus queries (issue 4).
//
// Independent of lib/. The ray (RayInput, rules of planar_oracle.hpp / quadric_oracle.hpp) meets
// the torus (context.md: centre c, axis a != 0, major R > 0, minor r > 0, r >= R allowed) where
// the quartic
//     g(t) = (|q|² + R² - r²)²·(a·a) - 4R²·(|q|²(a·a) - (q·a)²),   q = e + t d - c,
// vanishes (the definition multiplied by a·a > 0: inside is g < 0). Its five coefficients are
// exact rationals of the input doubles (torus_quartic).
//
// What is exact and what is certified:
//   exact      the verdict, the number of distinct real roots in (t_min', t_max'] and on R
//              (Sturm sequences of the square-free part over Q, signs of integer polynomials at
//              rational points), the multiplicity of the first root (gcd chain), and every
//              comparison of the root with a rational or a double (compare, within, to_double,
//              to_float: exact signs of the square-free part at the rational).
//   certified  the first root t* as an enclosure [lower(), upper()] of dyadic rationals:
//              either lower() == upper() == t* (is_exact(): a rational root, verified by an
//              exact zero of h; guaranteed to be found when it is dyadic with at most 200
//              significant bits (the coarsest dyadic of the final enclosure) or p/q with q < 2^64
//              and |t*| < 2^80 (the simplest rational of the enclosure); other rational roots
//              may be reported as enclosures, which are equally certified) or lower() < t* < upper() with
//              h(lower())·h(upper()) < 0 (h the square-free part), width
//              <= 2^-210·min(|lower()|, |upper()|), one sign, and one binade: no power of two
//              strictly between them, so floor(log2 t*) and ulp_T(t*) are exact.
//              ulp_error_bounds: lower <= |candidate - t*| / ulp_T(t*) <= upper with
//              upper - lower < 2^-150 ULP + 2 double-ulps of the bounds (below).
//
// Floating-point environment: as everywhere in the oracle (own SSE mode, caller's restored).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <CGAL/Gmpq.h>

#include "quadric_oracle.hpp"

namespace rayproof::oracle {

/// Torus: centre, axis (any non-zero vector), major radius R, minor radius r.
struct TorusInput {
    double center[3];
    double axis[3];
    double major;
    double minor;
};

namespace detail {
struct RootPoly;
struct RootEnclosureAccess;
} // namespace detail

/// A real root t* of a polynomial with rational coefficients, given by a certified enclosure
/// (see the header comment). Copies share the polynomial (immutable, thread-safe to share).
class RootEnclosure {
public:
    /// The exact root 0.
    RootEnclosure();
    const CGAL::Gmpq& lower() const noexcept { return lo_; }
    const CGAL::Gmpq& upper() const noexcept { return hi_; }
    /// True iff lower() == upper() == t* exactly.
    bool is_exact() const noexcept { return exact_; }
    /// Multiplicity of t* as a root of the polynomial (torus: of g); even = tangent (g touches 0
    /// without changing sign).
    int multiplicity() const noexcept { return multiplicity_; }
    /// Rigorous double enclosure: lower_double() <= t* <= upper_double().
    double lower_double() const noexcept { return lo_d_; }
    double upper_double() const noexcept { return hi_d_; }

private:
    CGAL::Gmpq lo_, hi_;
    bool exact_ = true;
    int multiplicity_ = 1;
    int sign_below_ = 0; // sign of the square-free part on (lo, t*) (non-exact)
    double lo_d_ = 0, hi_d_ = 0;
    std::shared_ptr<const detail::RootPoly> poly_;
    friend struct detail::RootEnclosureAccess;
};

/// Exact sign of t* - x (-1, 0, +1). A NaN x throws std::invalid_argument; ±inf compare as
/// below / above every root.
int compare(const RootEnclosure& root, double x);
int compare(const RootEnclosure& root, const CGAL::Gmpq& x);
/// Exact sign of t* - x for a quadratic irrational x (closed-form roots): the square-free part
/// is evaluated exactly in Q(sqrt r).
int compare(const RootEnclosure& root, const ExactRoot& x);
/// Exact |candidate - t*| <= bound (conventions of within(ExactRoot, ...)).
bool within(const RootEnclosure& root, double candidate, double bound);
/// t* correctly rounded to nearest-even double / float (exact decisions at the midpoints).
double to_double(const RootEnclosure& root);
float to_float(const RootEnclosure& root);

/// Certified ULP error: lower <= |candidate - t*| / ulp_T(t*) <= upper (ulp_T as in
/// ulp_error(ExactRoot, ...): 2^(floor(log2|t*|) - p + 1), denorm_min of T below the normal
/// range, binade decided exactly). value is |candidate - m| / ulp_T(t*) rounded to nearest for
/// the midpoint m of the enclosure (the exact error when is_exact()); 0 iff candidate == t*.
/// upper - lower <= (upper() - lower())/ulp_T(t*) + rounding, and the enclosure's width makes
/// that below 2^-150 ULP (2^-157 for float64, 2^-186 for float32 cases; see torus_oracle.cpp).
/// Non-finite candidate: all three +inf.
struct UlpBounds {
    double lower = 0, value = 0, upper = 0;
};
UlpBounds ulp_error_bounds(const RootEnclosure& root, double candidate, Precision precision);
/// ulp_error_bounds(...).value.
double ulp_error(const RootEnclosure& root, double candidate, Precision precision);

/// "[lo, hi] ~= 30 digits (width 2^-k, multiplicity m)" for diagnostics.
std::string describe(const RootEnclosure& root);

/// Exact answer of a ray–torus case.
struct TorusAnswer {
    CurvedVerdict verdict = CurvedVerdict::invalid;
    RootEnclosure t;        ///< the first root of g in (t_min', t_max'] (hits)
    bool tangent = false;   ///< t.multiplicity() is even (hits)
    int roots_in_range = 0; ///< distinct real roots of g in (t_min', t_max'] (valid cases)
    /// Distinct real roots of g on R (valid cases); -1 when the bounding-ball filter proved the
    /// miss without building g.
    int real_roots = -1;
};

/// Finite centre and axis, axis != 0, finite R > 0, finite r > 0 (-0 and NaN invalid).
bool is_valid(const TorusInput& torus);

/// The exact coefficients of g (index i: coefficient of t^i); leading (d·d)²(a·a) > 0. Requires
/// finite values (std::invalid_argument otherwise).
std::array<CGAL::Gmpq, 5> torus_quartic(const RayInput& ray, const TorusInput& torus);

/// The exact verdict: invalid per the rules, a miss when the closed segment [t_min', t_max'] is
/// proven (Interval_nt) to miss the ball |q| <= R + r, else hit iff the Sturm count of g's
/// square-free part on (t_min', t_max'] is positive. Throws std::invalid_argument for a float32
/// case whose finite values are not floats.
CurvedVerdict classify_torus(const RayInput& ray, const TorusInput& torus, Precision precision);
/// classify_torus plus the certified first root (isolated by Sturm bisection, refined by
/// safeguarded MPFR Newton whose iterates are classified by exact signs, exact-sign bisection as
/// the fallback), its multiplicity and the root counts.
TorusAnswer solve_torus(const RayInput& ray, const TorusInput& torus, Precision precision);
/// Every distinct root of g in (t_min', t_max'], ascending, each certified as above (empty for
/// invalid input and misses). Its size equals solve_torus(...).roots_in_range.
std::vector<RootEnclosure> torus_roots(const RayInput& ray, const TorusInput& torus, Precision precision);

} // namespace rayproof::oracle
