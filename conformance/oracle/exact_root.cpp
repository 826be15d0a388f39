// conformance/oracle/exact_root.cpp — the exact number x + s·sqrt(r): construction, exact
// comparison, exact interval membership, correctly rounded conversion, description.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::sgn;
using detail::sign_sum_sqrt;

// ---- construction ---------------------------------------------------------------------------

ExactRoot::ExactRoot() : x_(0), r_(0) {}

ExactRoot::ExactRoot(const Gmpq& q) : x_(q), r_(0) { enclose(); }

ExactRoot::ExactRoot(double x) : r_(0)
{
    if (!std::isfinite(x)) throw std::invalid_argument("rayproof::oracle: ExactRoot of a non-finite double");
    x_ = Gmpq(x);
    lo_ = hi_ = x;
}

ExactRoot ExactRoot::quadratic(const Gmpq& x, int s, const Gmpq& r)
{
    if (s < -1 || s > 1 || sgn(r) < 0)
        throw std::invalid_argument("rayproof::oracle: quadratic needs s in {-1,0,1} and r >= 0");
    ExactRoot v;
    v.x_ = x;
    if (s != 0 && sgn(r) != 0) {
        Gmpq rc(r.mpq()); // a deep copy (Gmpq shares storage) in lowest terms, so that "not both
                          // squares" means "irrational square root"
        mpq_canonicalize(rc.mpq());
        const mpz_srcptr num = mpq_numref(rc.mpq()), den = mpq_denref(rc.mpq());
        if (mpz_perfect_square_p(num) && mpz_perfect_square_p(den)) {
            // r = (n/m)² exactly (Gmpq is canonical: n/m in lowest terms iff n², m² are).
            Gmpq root;
            mpz_sqrt(mpq_numref(root.mpq()), num);
            mpz_sqrt(mpq_denref(root.mpq()), den);
            v.x_ = s > 0 ? x + root : x - root;
        } else {
            v.r_ = rc;
            v.s_ = s;
        }
    }
    v.enclose();
    return v;
}

void ExactRoot::enclose()
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    const std::pair<double, double> xi = CGAL::to_interval(x_); // rigorous (MPFR, round away)
    if (s_ == 0) {
        lo_ = xi.first;
        hi_ = xi.second;
        return;
    }
    const std::pair<double, double> ri = CGAL::to_interval(r_);
    detail::UpwardScope up;
    const detail::I v = s_ > 0 ? detail::I(xi.first, xi.second) + CGAL::sqrt(detail::I(ri.first, ri.second))
                               : detail::I(xi.first, xi.second) - CGAL::sqrt(detail::I(ri.first, ri.second));
    lo_ = v.inf();
    hi_ = v.sup();
    if (std::isnan(lo_) || std::isnan(hi_)) {
        lo_ = -std::numeric_limits<double>::infinity();
        hi_ = std::numeric_limits<double>::infinity();
    }
}

int ExactRoot::sign() const
{
    if (lo_ > 0) return 1;
    if (hi_ < 0) return -1;
    return sign_sum_sqrt(x_, s_, r_);
}

// ---- comparison -----------------------------------------------------------------------------

namespace {

// Exact sign of p + u·sqrt(m) + v·sqrt(n) (u, v in {-1,0,1}; m, n >= 0). With S = u√m + v√n,
// sign(S) is u when u = v and u·sign(m - n) otherwise; when p and S have opposite signs,
// sign = sign(p)·sign(p² - S²) and p² - S² = (p² - m - n) - 2uv·sqrt(mn) = q + (-uv)·sqrt(4mn).
int sign_sum_two_sqrt(const Gmpq& p, int u, const Gmpq& m, int v, const Gmpq& n)
{
    if (u == 0 || sgn(m) == 0) return sign_sum_sqrt(p, v, n);
    if (v == 0 || sgn(n) == 0) return sign_sum_sqrt(p, u, m);
    const int ss = u == v ? u : u * sgn(m - n);
    const int sp = sgn(p);
    if (ss == 0) return sp;
    if (sp == 0 || sp == ss) return ss;
    const Gmpq q = p * p - m - n;
    const Gmpq mn4 = m * n * Gmpq(4);
    return sp * sign_sum_sqrt(q, -u * v, mn4);
}

} // namespace

namespace detail {
/// Exact sign of root - q.
int compare_q(const ExactRoot& a, const Gmpq& q)
{
    return sign_sum_sqrt(a.rational_part() - q, a.sqrt_sign(), a.radicand());
}
} // namespace detail

int compare(const ExactRoot& a, const ExactRoot& b)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (a.upper() < b.lower()) return -1;
    if (a.lower() > b.upper()) return 1;
    return sign_sum_two_sqrt(a.rational_part() - b.rational_part(), a.sqrt_sign(), a.radicand(),
                             -b.sqrt_sign(), b.radicand());
}

int compare(const ExactRoot& a, double b)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (std::isnan(b)) throw std::invalid_argument("rayproof::oracle: compare with NaN");
    if (a.upper() < b) return -1;
    if (a.lower() > b) return 1;
    if (std::isinf(b)) return b > 0 ? -1 : 1;
    return detail::compare_q(a, Gmpq(b));
}

bool within(const ExactRoot& root, double candidate, double bound)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    if (std::isnan(candidate) || std::isnan(bound) || bound < 0) return false;
    if (std::isinf(bound)) return true;
    if (std::isinf(candidate)) return false;
    {
        // Filter: enclosures of candidate ∓ bound against the root's enclosure.
        detail::UpwardScope up;
        const detail::I lo = detail::I(candidate) - detail::I(bound);
        const detail::I hi = detail::I(candidate) + detail::I(bound);
        if (root.lower() >= lo.sup() && root.upper() <= hi.inf()) return true;
        if (root.upper() < lo.inf() || root.lower() > hi.sup()) return false;
    }
    const Gmpq c(candidate), b(bound);
    return detail::compare_q(root, c - b) >= 0 && detail::compare_q(root, c + b) <= 0;
}

// ---- correctly rounded conversion -------------------------------------------------------------

namespace {

template <class T>
bool odd_significand(T y)
{
    if constexpr (sizeof(T) == 8) {
        std::uint64_t u;
        std::memcpy(&u, &y, 8);
        return (u & 1u) != 0;
    } else {
        std::uint32_t u;
        std::memcpy(&u, &y, 4);
        return (u & 1u) != 0;
    }
}

// Correct rounding to nearest-even of v to T, starting from an approximation y: y is moved to a
// neighbour while v lies beyond (or, for odd y, exactly on) the midpoint toward it. Adjacent
// values of T have significands of opposite parity, so ties settle on the even one.
template <class T>
T round_nearest(const ExactRoot& v, T y)
{
    using L = std::numeric_limits<T>;
    // max + ulp(max)/2: the overflow threshold of round-to-nearest.
    const Gmpq threshold = Gmpq(double(L::max())) + detail::pow2(L::max_exponent - 1 - L::digits);
    const T inf = L::infinity();
    for (;;) {
        if (std::isinf(y)) {
            const int c = y > 0 ? detail::compare_q(v, threshold) : -detail::compare_q(v, -threshold);
            if (c >= 0) return y;
            y = y > 0 ? L::max() : -L::max();
            continue;
        }
        const T dn = std::nextafter(y, -inf), up = std::nextafter(y, inf);
        const Gmpq gy(double{y});
        const Gmpq lo_mid = std::isinf(dn) ? -threshold : (gy + Gmpq(double{dn})) / Gmpq(2);
        const Gmpq hi_mid = std::isinf(up) ? threshold : (gy + Gmpq(double{up})) / Gmpq(2);
        int c = detail::compare_q(v, lo_mid);
        if (c < 0 || (c == 0 && odd_significand(y))) {
            y = dn;
            continue;
        }
        c = detail::compare_q(v, hi_mid);
        if (c > 0 || (c == 0 && odd_significand(y))) {
            y = up;
            continue;
        }
        if (y == T(0)) return v.sign() < 0 ? -T(0) : T(0);
        return y;
    }
}

// An approximation of v (relative error below 2^-125 before the final rounding to T).
template <class T>
T approximate(const ExactRoot& v)
{
    detail::Mpfr m(128);
    detail::abs_sum_sqrt(m.get(), v.rational_part(), v.sqrt_sign(), v.radicand());
    if (v.sign() < 0) mpfr_neg(m.get(), m.get(), MPFR_RNDN);
    if constexpr (sizeof(T) == 8) return mpfr_get_d(m.get(), MPFR_RNDN);
    else return mpfr_get_flt(m.get(), MPFR_RNDN);
}

} // namespace

double to_double(const ExactRoot& root)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    return round_nearest<double>(root, approximate<double>(root));
}

float to_float(const ExactRoot& root)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    return round_nearest<float>(root, approximate<float>(root));
}

// ---- description ----------------------------------------------------------------------------

namespace {

// "n" or "n/d" in decimal (GMP's canonical form).
std::string text(const Gmpq& q)
{
    char* s = mpq_get_str(nullptr, 10, q.mpq());
    std::string out(s);
    void (*free_fn)(void*, std::size_t) = nullptr;
    mp_get_memory_functions(nullptr, nullptr, &free_fn);
    free_fn(s, out.size() + 1);
    return out;
}

} // namespace

std::string describe(const ExactRoot& root)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    std::ostringstream os;
    os << text(root.rational_part());
    if (root.sqrt_sign() != 0)
        os << (root.sqrt_sign() > 0 ? " + sqrt(" : " - sqrt(") << text(root.radicand()) << ")";
    detail::Mpfr m(detail::mpfr_bits);
    detail::abs_sum_sqrt(m.get(), root.rational_part(), root.sqrt_sign(), root.radicand());
    if (root.sign() < 0) mpfr_neg(m.get(), m.get(), MPFR_RNDN);
    char* text = nullptr;
    if (mpfr_asprintf(&text, "%.30Re", m.get()) >= 0 && text) {
        os << " ~= " << text;
        mpfr_free_str(text);
    }
    return os.str();
}

} // namespace rayproof::oracle
