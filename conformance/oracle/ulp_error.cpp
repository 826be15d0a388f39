// conformance/oracle/ulp_error.cpp — the error of a candidate t in ULPs of T at the exact root.
#include <cmath>
#include <limits>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::sgn;

namespace {

// floor(log2|q|) of a non-zero rational, exactly: with bit lengths nb, db of numerator and
// denominator, |q| lies in (2^(nb-db-1), 2^(nb-db+1)), and one integer comparison decides.
long floor_log2_rational(const Gmpq& q)
{
    const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
    const long nb = static_cast<long>(mpz_sizeinbase(num, 2));
    const long db = static_cast<long>(mpz_sizeinbase(den, 2));
    const long k = nb - db;
    mpz_t lhs, rhs; // compare |num| with den·2^k
    mpz_init(lhs);
    mpz_init(rhs);
    mpz_abs(lhs, num);
    mpz_set(rhs, den);
    if (k >= 0) mpz_mul_2exp(rhs, rhs, static_cast<mp_bitcnt_t>(k));
    else mpz_mul_2exp(lhs, lhs, static_cast<mp_bitcnt_t>(-k));
    const int c = mpz_cmp(lhs, rhs);
    mpz_clear(lhs);
    mpz_clear(rhs);
    return c >= 0 ? k : k - 1;
}

// Exact sign of |v| - 2^k for v != 0: |v| - 2^k = sv·(v - sv·2^k) with sv = sign(v).
int compare_abs_pow2(const ExactRoot& v, int sv, long k)
{
    const Gmpq p = sv > 0 ? Gmpq(v.rational_part() - detail::pow2(k)) : Gmpq(v.rational_part() + detail::pow2(k));
    return sv * detail::sign_sum_sqrt(p, v.sqrt_sign(), v.radicand());
}

// floor(log2|v|) of an irrational v, exactly. The MPFR magnitude m (relative error below
// 2^-253, see abs_sum_sqrt) lies in [2^(e-1), 2^e); when it is at least 2^-240 (relative) away
// from both ends, so is |v|, and the binade is e - 1; otherwise exact comparisons with powers
// of two decide (v is irrational, so never equal to one).
long floor_log2_irrational(const ExactRoot& v)
{
    detail::Mpfr m(detail::mpfr_bits);
    detail::abs_sum_sqrt(m.get(), v.rational_part(), v.sqrt_sign(), v.radicand());
    const long e = static_cast<long>(mpfr_get_exp(m.get()));
    long k = e - 1;
    // lo = 2^k + 2^(k-240), hi = 2^(k+1) - 2^(k-239): both exact at 256 bits.
    detail::Mpfr lo(detail::mpfr_bits), hi(detail::mpfr_bits), tiny(detail::mpfr_bits);
    mpfr_set_ui_2exp(lo.get(), 1, static_cast<mpfr_exp_t>(k), MPFR_RNDN);
    mpfr_set_ui_2exp(hi.get(), 1, static_cast<mpfr_exp_t>(k + 1), MPFR_RNDN);
    mpfr_set_ui_2exp(tiny.get(), 1, static_cast<mpfr_exp_t>(k - 240), MPFR_RNDN);
    mpfr_add(lo.get(), lo.get(), tiny.get(), MPFR_RNDN);
    mpfr_mul_2ui(tiny.get(), tiny.get(), 1, MPFR_RNDN);
    mpfr_sub(hi.get(), hi.get(), tiny.get(), MPFR_RNDN);
    if (mpfr_cmp(m.get(), lo.get()) >= 0 && mpfr_cmp(m.get(), hi.get()) <= 0) return k;
    const int sv = v.sign();
    while (compare_abs_pow2(v, sv, k) < 0) --k;
    while (compare_abs_pow2(v, sv, k + 1) >= 0) ++k;
    return k;
}

} // namespace

double ulp_error(const ExactRoot& root, double candidate, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (!std::isfinite(candidate)) return std::numeric_limits<double>::infinity();
    const bool single = precision == Precision::float32;
    const long digits = single ? 24 : 53;
    const long emin = single ? -126 : -1022; // exponent of the smallest normal
    const int sv = root.sign();
    long k = emin - 1; // below the normal range: subnormal spacing
    if (sv != 0) k = root.is_rational() ? floor_log2_rational(root.rational_part()) : floor_log2_irrational(root);
    const long ulp_exp = (k < emin ? emin : k) - digits + 1;

    // |candidate - root| = |(candidate - x) - s·sqrt(r)|, evaluated without cancellation.
    const Gmpq p = Gmpq(candidate) - root.rational_part();
    if (root.is_rational() && sgn(p) == 0) return 0.0;
    detail::Mpfr m(detail::mpfr_bits);
    detail::abs_sum_sqrt(m.get(), p, -root.sqrt_sign(), root.radicand());
    mpfr_mul_2si(m.get(), m.get(), -ulp_exp, MPFR_RNDN); // exact scaling
    const double r = mpfr_get_d(m.get(), MPFR_RNDN);
    // A non-zero error never reports 0 (it could only underflow below 2^-1075 ULP).
    return r == 0.0 ? std::numeric_limits<double>::denorm_min() : r;
}

} // namespace rayproof::oracle
