// conformance/oracle/detail/curved_poly.hpp — exact univariate polynomial algebra over the
// rationals and certified real-root isolation / refinement (Sturm sequences, exact-sign
// bisection, MPFR Newton certified by exact signs). Used by the torus oracle; shape-agnostic.
// Not part of the oracle's API.
#pragma once

#include <memory>
#include <vector>

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

namespace rayproof::oracle::detail {

/// A polynomial over Q: coefficient of t^i at index i; trimmed (back() != 0), the zero
/// polynomial is empty.
using QPoly = std::vector<CGAL::Gmpq>;

/// Degree, -1 for the zero polynomial.
int degree(const QPoly& p);
/// Removes zero leading coefficients.
void trim(QPoly& p);
QPoly derivative(const QPoly& p);
/// Euclidean division a = q·b + r, deg r < deg b (b != 0), exactly.
void divide(const QPoly& a, const QPoly& b, QPoly& q, QPoly& r);
/// The monic greatest common divisor (the zero polynomial for gcd(0, 0)).
QPoly gcd(QPoly a, QPoly b);
/// p / gcd(p, p'): the same distinct roots, all simple. Its leading coefficient is lc(p).
QPoly square_free(const QPoly& p);

/// A positive rational multiple of a QPoly with coefficients in Z (common powers of two removed;
/// the full content only for very large coefficients): the same sign at every point, the same
/// roots.
struct ZPoly {
    std::vector<CGAL::Gmpz> c;
    int degree() const { return static_cast<int>(c.size()) - 1; }
};
ZPoly integer_multiple(const QPoly& p);
/// Exact sign of p(x): sign of Σ c_i num^i den^(n-i) (den > 0), shifts for dyadic x.
int sign_at(const ZPoly& p, const CGAL::Gmpq& x);
/// Exact value p(x) (for tests and diagnostics).
CGAL::Gmpq value_at(const ZPoly& p, const CGAL::Gmpq& x);
/// Sign of p at +inf (side = +1) or -inf (side = -1).
int sign_at_infinity(const ZPoly& p, int side);

/// exact floor(log2|x|) of a non-zero rational.
long floor_log2(const CGAL::Gmpq& x);
/// 2^k as a rational.
CGAL::Gmpq power_of_two(long k);

/// The Sturm sequence p0 = f, p1 = f', p_{k+1} = -rem(p_{k-1}, p_k) of a polynomial over Z,
/// each element scaled by a positive constant (computed with pseudo-remainders and content
/// removal: integer arithmetic only). Sturm's theorem (zeros skipped): for square-free f the
/// number of distinct real roots in (a, b] is variations(a) - variations(b) for any a < b, roots
/// at a or b included (at a root c, V(c) = V(c+) = V(c-) - 1).
class SturmSequence {
public:
    SturmSequence() = default;
    explicit SturmSequence(const ZPoly& f);
    /// True iff the chain ended in a non-zero constant: gcd(f, f') = 1, f square-free.
    bool square_free() const { return square_free_; }
    /// The last element: a constant when square-free, else gcd(f, f') up to a constant.
    const ZPoly& last() const { return seq_.back(); }
    int variations(const CGAL::Gmpq& x) const;
    int variations_at_infinity(int side) const;
    std::size_t size() const { return seq_.size(); }

private:
    std::vector<ZPoly> seq_;
    bool square_free_ = false;
};

/// The polynomial an isolated root refers to: its square-free part h (the root is a simple root
/// of h, so h changes sign there) as an integer multiple.
struct RootPoly {
    ZPoly h;
};

/// (lo, hi] containing exactly one distinct root.
struct Bracket {
    CGAL::Gmpq lo, hi;
};

/// A refined root: lo == hi == the root (exact) or lo < root < hi with, certified:
/// h(lo)·h(hi) < 0 (both non-zero), hi - lo <= 2^-210·min(|lo|, |hi|), lo and hi of one sign,
/// and no power of two strictly between |lo| and |hi| (so floor(log2|x|) is the same for every
/// x in the open interval, the root's included). multiplicity: of the root in the original
/// polynomial (1 .. degree).
struct Refined {
    CGAL::Gmpq lo, hi;
    bool exact = false;
    int multiplicity = 1;
    int sign_below = 0; ///< sign of h on (lo, root) (non-exact roots)
};

/// log2 of the certified relative width: hi - lo <= 2^-width_bits·min(|lo|, |hi|).
constexpr long width_bits = 210;

/// Exact real-root isolation and refinement for one non-constant polynomial p over Q.
class RealRootFinder {
public:
    explicit RealRootFinder(const QPoly& p);
    /// Distinct real roots in (a, b] (a < b), exact (Sturm).
    int count(const CGAL::Gmpq& a, const CGAL::Gmpq& b) const;
    /// Distinct real roots on R, exact (Sturm).
    int count_all() const;
    /// The first root in (a, b] isolated in a bracket (lo, hi] ⊂ (a, b] holding exactly one
    /// distinct root (Sturm counts at bisection points). False when (a, b] holds no root.
    bool first_root(const CGAL::Gmpq& a, const CGAL::Gmpq& b, Bracket& out) const;
    /// Certified narrow enclosure of the root of an isolating bracket (see Refined).
    Refined refine(const Bracket& bracket) const;
    const QPoly& poly() const { return p_; }
    std::shared_ptr<const RootPoly> root_poly() const { return root_poly_; }
    /// exact sign of h at x
    int sign_h(const CGAL::Gmpq& x) const { return sign_at(root_poly_->h, x); }

private:
    QPoly p_;
    bool square_free_ = true; ///< p itself is square-free (every root simple)
    std::shared_ptr<const RootPoly> root_poly_;
    SturmSequence sturm_;
    long upper_exp_ = 0; ///< every root satisfies |t| < 2^upper_exp_
    long lower_exp_ = 0; ///< every non-zero root satisfies |t| > 2^lower_exp_
    CGAL::Gmpq split(const CGAL::Gmpq& lo, const CGAL::Gmpq& hi) const;
    /// Unverified approximation of the root in (lo, hi) (MPFR Newton, precision doubling to 320
    /// bits, bracket kept with MPFR signs): true with |step| <= 2^-230 |x| at the end.
    bool approximate(const CGAL::Gmpq& lo, const CGAL::Gmpq& hi, int below, CGAL::Gmpq& out) const;
    bool vanishes(const QPoly& q, const Refined& r) const;
};

/// The simplest rational (smallest denominator, then smallest |numerator|) in [a, b], a <= b
/// (continued fractions, integer arithmetic). False when its denominator has more than
/// max_den_bits bits (max_den_bits < 0: no limit); `out` is then unspecified.
bool simplest_rational(const CGAL::Gmpq& a, const CGAL::Gmpq& b, CGAL::Gmpq& out, long max_den_bits = -1);
/// The dyadic m·2^j in [lo, hi] with the largest j (lo < hi, 0 not in [lo, hi]).
CGAL::Gmpq coarsest_dyadic(const CGAL::Gmpq& lo, const CGAL::Gmpq& hi);

} // namespace rayproof::oracle::detail
