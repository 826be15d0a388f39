// conformance/oracle/detail/exact_query.cpp — exact (Gmpq) evaluation of the ray–sphere
// polynomials, the interval root enclosures, MPFR magnitude evaluation and the validity rules.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle::detail {

// ---- validity -------------------------------------------------------------------------------

bool ray_is_valid(const double e[3], const double d[3], double t_min, double t_max) noexcept
{
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(e[k]) || !std::isfinite(d[k])) return false;
    const bool nonzero = d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0; // -0 == 0
    return nonzero && t_min < t_max; // false when either bound is NaN
}

bool sphere_is_valid(const double c[3], double radius) noexcept
{
    return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && std::isfinite(radius) &&
           radius > 0.0; // false for NaN, -0, 0 and negative radii
}

namespace {

// True iff the finite double v is exactly a float: |v| <= FLT_MAX and v·2^k is an integer for
// k = min(24 - e, 149), where v = m·2^e with m in [0.5, 1) (24 significant bits, none below the
// float subnormal spacing 2^-149). Decided with exact power-of-two scalings only; no float
// conversion is involved (GCC 12.2's SLP vectorizer can drop double(float(x)) round trips).
bool is_float_value(double v) noexcept
{
    if (v == 0.0) return true;
    if (!(std::abs(v) <= static_cast<double>(max_of(Precision::float32)))) return false;
    int e = 0;
    std::frexp(v, &e);
    const int k = std::min(24 - e, 149);
    const double scaled = std::ldexp(v, k); // exact: |scaled| < 2^24, or v has no bits below 2^-149
    return std::trunc(scaled) == scaled;
}

} // namespace

void check_precision(const double* values, int n, Precision precision)
{
    if (precision != Precision::float32) return;
    for (int k = 0; k < n; ++k) {
        const double v = values[k];
        if (std::isnan(v) || std::isinf(v)) continue;
        if (!is_float_value(v))
            throw std::invalid_argument("rayproof::oracle: a float32 case holds a value that is not a float");
    }
}

// ---- exact evaluation -----------------------------------------------------------------------

ExactQuery::ExactQuery(const double e[3], const double d[3], const double c[3], double radius)
    : a_(0), b_(0), cc_(0)
{
    // Gmpq(double) is exact (mpq_set_d) for every finite double, subnormals included.
    for (int k = 0; k < 3; ++k) {
        const CGAL::Gmpq dk(d[k]);
        const CGAL::Gmpq pk = CGAL::Gmpq(c[k]) - CGAL::Gmpq(e[k]);
        a_ += dk * dk;
        b_ += dk * pk;
        cc_ += pk * pk;
    }
    const CGAL::Gmpq r(radius);
    cc_ -= r * r;
}

const CGAL::Gmpq& ExactQuery::disc() const
{
    if (!have_disc_) {
        disc_ = b_ * b_ - a_ * cc_;
        have_disc_ = true;
    }
    return disc_;
}

int ExactQuery::sign_f(double t) const
{
    const CGAL::Gmpq tq(t);
    return sgn((a_ * tq - b_ - b_) * tq + cc_);
}

int ExactQuery::sign_g(double t) const
{
    return sgn(a_ * CGAL::Gmpq(t) - b_);
}

ExactRoot ExactQuery::root(Verdict which) const
{
    // (b ± sqrt(D))/a = b/a ± sqrt(D/a²) since a > 0.
    const CGAL::Gmpq x = b_ / a_;
    const CGAL::Gmpq r = disc() / (a_ * a_);
    if (sgn(r) < 0) throw std::logic_error("rayproof::oracle: root requested with D < 0");
    return ExactRoot::quadratic(x, which == Verdict::hit_near ? -1 : 1, r);
}

// ---- interval root enclosure ------------------------------------------------------------------

I IntervalQuery::root(int sign) const
{
    // D >= 0 holds exactly, so the lower end may be clamped to 0.
    const I dd(std::max(0.0, disc.inf()), std::max(0.0, disc.sup()));
    const I sq = CGAL::sqrt(dd);
    I r = (sign < 0 ? b - sq : b + sq) / a;
    // Press form for the root that cancels: with q = b + sign(b) sqrt(D) (no cancellation), the
    // other root is cc / q. Both enclosures hold, so their intersection does too.
    const int sb = certain_sign(b);
    if ((sb == 1 || sb == -1) && sb != sign) {
        const I q = sb > 0 ? b + sq : b - sq;
        if (certain_sign(q) == sb) {
            const I cc = CGAL::square(dp[0]) + CGAL::square(dp[1]) + CGAL::square(dp[2]) - rr;
            const I alt = cc / q;
            if (!std::isnan(alt.inf()) && !std::isnan(alt.sup())) {
                const double lo = std::max(r.inf(), alt.inf()), hi = std::min(r.sup(), alt.sup());
                if (lo <= hi) r = I(lo, hi);
            }
        }
    }
    if (std::isnan(r.inf()) || std::isnan(r.sup())) r = I::largest();
    return r;
}

// ---- MPFR magnitude -------------------------------------------------------------------------

void abs_sum_sqrt(mpfr_ptr out, const CGAL::Gmpq& p, int s, const CGAL::Gmpq& r)
{
    const mpfr_prec_t prec = mpfr_get_prec(out);
    const int sp = sgn(p);
    if (s == 0 || sgn(r) == 0) {
        mpfr_set_q(out, p.mpq(), MPFR_RNDN);
        mpfr_abs(out, out, MPFR_RNDN);
        return;
    }
    Mpfr root(prec);
    mpfr_set_q(root.get(), r.mpq(), MPFR_RNDN);
    mpfr_sqrt(root.get(), root.get(), MPFR_RNDN);
    Mpfr ap(prec);
    mpfr_set_q(ap.get(), p.mpq(), MPFR_RNDN);
    mpfr_abs(ap.get(), ap.get(), MPFR_RNDN);
    if (sp == 0 || sp == s) { // |p| + sqrt(r): both non-negative
        mpfr_add(out, ap.get(), root.get(), MPFR_RNDN);
        return;
    }
    // |p - sqrt(r)| = |p² - r| / (|p| + sqrt(r)), numerator exact.
    CGAL::Gmpq num = p * p - r;
    if (sgn(num) < 0) num = -num;
    Mpfr den(prec);
    mpfr_add(den.get(), ap.get(), root.get(), MPFR_RNDN);
    mpfr_set_q(out, num.mpq(), MPFR_RNDN);
    mpfr_div(out, out, den.get(), MPFR_RNDN);
}

} // namespace rayproof::oracle::detail
