// conformance/oracle/detail/curved_poly.cpp — exact polynomial algebra over Q, Sturm sequences,
// certified isolation and refinement of real roots.
//
// Sources: Sturm's theorem as in Basu, Pollack, Roy, "Algorithms in Real Algebraic Geometry"
// (2nd ed., §2.2.2; the half-open count (a, b] follows from V(c) = V(c+) at every root c);
// Fujiwara's root bound (M. Fujiwara, Tohoku Math. J. 10, 1916); safeguarded Newton ("rtsafe",
// Press et al., Numerical Recipes §9.4) whose every iterate is classified by an exact sign, so
// the bracket is always certified; simplest rational in an interval via continued fractions
// (Stern–Brocot).
#include <algorithm>
#include <climits>
#include <memory>
#include <stdexcept>

#include <mpfr.h>

#include "detail/curved_poly.hpp"

namespace rayproof::oracle::detail {

using CGAL::Gmpq;
using CGAL::Gmpz;

namespace {

int qsign(const Gmpq& q)
{
    return mpq_sgn(q.mpq());
}

// RAII mpz_t.
class Z {
public:
    Z() { mpz_init(v_); }
    ~Z() { mpz_clear(v_); }
    Z(const Z&) = delete;
    Z& operator=(const Z&) = delete;
    mpz_ptr get() { return v_; }

private:
    mpz_t v_;
};

// RAII mpfr_t.
class F {
public:
    explicit F(mpfr_prec_t p) { mpfr_init2(v_, p); }
    ~F() { mpfr_clear(v_); }
    F(const F&) = delete;
    F& operator=(const F&) = delete;
    mpfr_ptr get() { return v_; }

private:
    mpfr_t v_;
};

// |x| in (2^(e-1), 2^(e+1)) for e = approx_log2(x), x != 0.
long approx_log2(const Gmpq& x)
{
    return static_cast<long>(mpz_sizeinbase(mpq_numref(x.mpq()), 2)) -
           static_cast<long>(mpz_sizeinbase(mpq_denref(x.mpq()), 2));
}

long floor_div(long a, long b) // b > 0
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

long ceil_div(long a, long b)
{
    return -floor_div(-a, b);
} // b > 0

long bits(const Gmpz& z)
{
    return static_cast<long>(mpz_sizeinbase(z.mpz(), 2));
}

// Fujiwara: every root t of Σ c_i t^i (c_n != 0) has |t| <= 2·max_j |c_{n-j}/c_n|^(1/j) <
// 2^(1 + max_j ceil((bits(c_{n-j}) - bits(c_n) + 1)/j)), using 2^(b-1) <= |c| < 2^b.
// Returns that exponent (0 when every root is 0).
long fujiwara_exp(const std::vector<Gmpz>& c)
{
    const long n = static_cast<long>(c.size()) - 1;
    const long bn = bits(c[static_cast<std::size_t>(n)]);
    bool any = false;
    long best = 0;
    for (long j = 1; j <= n; ++j) {
        const Gmpz& cj = c[static_cast<std::size_t>(n - j)];
        if (mpz_sgn(cj.mpz()) == 0) continue;
        const long e = ceil_div(bits(cj) - bn + 1, j);
        if (!any || e > best) best = e;
        any = true;
    }
    return any ? best + 1 : 0;
}

bool narrow(const Gmpq& lo, const Gmpq& hi)
{
    const int sl = qsign(lo), sh = qsign(hi);
    if (!(sl > 0 || sh < 0)) return false; // 0 in [lo, hi]
    const Gmpq w = (hi - lo) * power_of_two(width_bits);
    return sl > 0 ? w <= lo : w <= -hi;
}

// One Newton step h(x)/h'(x) at `prec` bits: xn = x - h/h' (exact dyadic), step = |h/h'|.
bool newton_step(const ZPoly& h, mpfr_prec_t prec, const Gmpq& x, Gmpq& xn, mpfr_ptr step, int* fsign = nullptr)
{
    F X(prec), f(prec), df(prec), c(prec);
    const int n = h.degree();
    mpfr_set_q(X.get(), x.mpq(), MPFR_RNDN);
    mpfr_set_z(f.get(), h.c[static_cast<std::size_t>(n)].mpz(), MPFR_RNDN);
    mpfr_set_ui(df.get(), 0, MPFR_RNDN);
    for (int i = n - 1; i >= 0; --i) {
        mpfr_fma(df.get(), df.get(), X.get(), f.get(), MPFR_RNDN); // h' = h'·x + h
        mpfr_set_z(c.get(), h.c[static_cast<std::size_t>(i)].mpz(), MPFR_RNDN);
        mpfr_fma(f.get(), f.get(), X.get(), c.get(), MPFR_RNDN); // h = h·x + c_i
    }
    if (fsign) *fsign = mpfr_number_p(f.get()) ? mpfr_sgn(f.get()) : 0;
    if (mpfr_zero_p(df.get()) || !mpfr_number_p(f.get()) || !mpfr_number_p(df.get())) return false;
    mpfr_div(step, f.get(), df.get(), MPFR_RNDN);
    if (!mpfr_number_p(step)) return false;
    mpfr_sub(X.get(), X.get(), step, MPFR_RNDN);
    if (!mpfr_number_p(X.get())) return false;
    mpfr_abs(step, step, MPFR_RNDN);
    Gmpq out;
    mpfr_get_q(out.mpq(), X.get());
    xn = out;
    return true;
}

// Divides by a positive common factor of the coefficients: always the largest power of two
// (shifts), and the full gcd only when the coefficients have grown large (a gcd of big integers
// costs far more than carrying a few hundred extra bits through the sign evaluations).
void remove_content(ZPoly& p)
{
    mp_bitcnt_t twos = ~mp_bitcnt_t(0);
    std::size_t bits = 0;
    for (const Gmpz& c : p.c)
        if (mpz_sgn(c.mpz()) != 0) {
            twos = std::min(twos, mpz_scan1(c.mpz(), 0));
            bits = std::max(bits, mpz_sizeinbase(c.mpz(), 2));
        }
    if (twos == ~mp_bitcnt_t(0)) return; // the zero polynomial
    Z g;
    if (bits > 4096) {
        for (const Gmpz& c : p.c) {
            mpz_gcd(g.get(), g.get(), c.mpz());
            if (mpz_cmp_ui(g.get(), 1) == 0) break;
        }
    }
    if (mpz_cmp_ui(g.get(), 1) > 0) {
        for (Gmpz& c : p.c) {
            Gmpz v;
            mpz_divexact(v.mpz(), c.mpz(), g.get());
            c = v;
        }
    } else if (twos > 0) {
        for (Gmpz& c : p.c) {
            Gmpz v;
            mpz_tdiv_q_2exp(v.mpz(), c.mpz(), twos);
            c = v;
        }
    }
}

} // namespace

// ---- polynomial algebra ------------------------------------------------------------------------

int degree(const QPoly& p)
{
    return static_cast<int>(p.size()) - 1;
}

void trim(QPoly& p)
{
    while (!p.empty() && qsign(p.back()) == 0) p.pop_back();
}

QPoly derivative(const QPoly& p)
{
    QPoly d;
    for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * Gmpq(static_cast<long>(i)));
    trim(d);
    return d;
}

void divide(const QPoly& a, const QPoly& b, QPoly& q, QPoly& r)
{
    if (b.empty()) throw std::invalid_argument("rayproof::oracle: polynomial division by zero");
    r = a;
    trim(r);
    const int db = degree(b);
    q.assign(static_cast<std::size_t>(std::max(0, degree(r) - db + 1)), Gmpq(0));
    while (degree(r) >= db) {
        const int k = degree(r) - db;
        const Gmpq coef = r.back() / b.back();
        q[static_cast<std::size_t>(k)] = coef;
        for (int j = 0; j < db; ++j) r[static_cast<std::size_t>(k + j)] -= coef * b[static_cast<std::size_t>(j)];
        r.pop_back(); // exactly zero by construction
        trim(r);
    }
    trim(q);
}

namespace {
QPoly monic(QPoly p)
{
    trim(p);
    if (p.empty()) return p;
    const Gmpq lc = p.back();
    for (Gmpq& c : p) c = c / lc;
    return p;
}
} // namespace

QPoly gcd(QPoly a, QPoly b)
{
    trim(a);
    trim(b);
    QPoly q, r;
    while (!b.empty()) {
        divide(a, b, q, r);
        a = std::move(b);
        b = monic(std::move(r));
    }
    return monic(std::move(a));
}

QPoly square_free(const QPoly& p)
{
    const QPoly g = gcd(p, derivative(p));
    QPoly q, r;
    divide(p, g, q, r);
    if (!r.empty()) throw std::logic_error("rayproof::oracle: inexact square-free division");
    return q;
}

ZPoly integer_multiple(const QPoly& p)
{
    ZPoly z;
    if (p.empty()) return z;
    Z l, t;
    mpz_set_ui(l.get(), 1);
    for (const Gmpq& c : p) mpz_lcm(l.get(), l.get(), mpq_denref(c.mpq()));
    z.c.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        mpz_divexact(t.get(), l.get(), mpq_denref(p[i].mpq()));
        mpz_mul(t.get(), t.get(), mpq_numref(p[i].mpq()));
        Gmpz v;
        mpz_set(v.mpz(), t.get());
        z.c[i] = v;
    }
    remove_content(z);
    return z;
}

int sign_at(const ZPoly& p, const Gmpq& x)
{
    const int n = p.degree();
    if (n < 0) return 0;
    if (n == 0) return mpz_sgn(p.c[0].mpz());
    const mpz_srcptr num = mpq_numref(x.mpq()), den = mpq_denref(x.mpq());
    const bool dyadic = mpz_popcount(den) == 1;
    const mp_bitcnt_t shift = dyadic ? mpz_scan1(den, 0) : 0;
    Z acc, term, qk;
    mpz_set(acc.get(), p.c[static_cast<std::size_t>(n)].mpz());
    mpz_set_ui(qk.get(), 1);
    // Σ c_i num^i den^(n-i) by Horner: acc <- acc·num + c_i·den^(n-i).
    for (int i = n - 1; i >= 0; --i) {
        mpz_mul(acc.get(), acc.get(), num);
        const mpz_srcptr ci = p.c[static_cast<std::size_t>(i)].mpz();
        if (mpz_sgn(ci) == 0) continue;
        if (dyadic) {
            mpz_mul_2exp(term.get(), ci, shift * static_cast<mp_bitcnt_t>(n - i));
        } else {
            mpz_pow_ui(qk.get(), den, static_cast<unsigned long>(n - i));
            mpz_mul(term.get(), ci, qk.get());
        }
        mpz_add(acc.get(), acc.get(), term.get());
    }
    return mpz_sgn(acc.get());
}

Gmpq value_at(const ZPoly& p, const Gmpq& x)
{
    Gmpq acc(0);
    for (int i = p.degree(); i >= 0; --i) acc = acc * x + Gmpq(p.c[static_cast<std::size_t>(i)]);
    return acc;
}

int sign_at_infinity(const ZPoly& p, int side)
{
    const int n = p.degree();
    if (n < 0) return 0;
    const int lc = mpz_sgn(p.c[static_cast<std::size_t>(n)].mpz());
    return (side < 0 && n % 2 == 1) ? -lc : lc;
}

long floor_log2(const Gmpq& q)
{
    // |q| in (2^(k-1), 2^(k+1)) with k = approx_log2; one integer comparison decides.
    const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
    const long k = approx_log2(q);
    Z lhs, rhs;
    mpz_abs(lhs.get(), num);
    mpz_set(rhs.get(), den);
    if (k >= 0)
        mpz_mul_2exp(rhs.get(), rhs.get(), static_cast<mp_bitcnt_t>(k));
    else
        mpz_mul_2exp(lhs.get(), lhs.get(), static_cast<mp_bitcnt_t>(-k));
    return mpz_cmp(lhs.get(), rhs.get()) >= 0 ? k : k - 1;
}

Gmpq power_of_two(long k)
{
    Gmpq q(1);
    if (k >= 0)
        mpq_mul_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(k));
    else
        mpq_div_2exp(q.mpq(), q.mpq(), static_cast<mp_bitcnt_t>(-k));
    return q;
}

bool simplest_rational(const Gmpq& a0, const Gmpq& b0, Gmpq& out, long max_den_bits)
{
    if (b0 < a0) throw std::invalid_argument("rayproof::oracle: simplest_rational of an empty interval");
    if (qsign(a0) <= 0 && qsign(b0) >= 0) {
        out = Gmpq(0);
        return true;
    }
    if (qsign(b0) < 0) {
        const bool ok = simplest_rational(-b0, -a0, out, max_den_bits);
        out = -out;
        return ok;
    }
    // 0 < a <= b: continued-fraction descent in integers (a = an/ad, b = bn/bd). While [a, b]
    // holds no integer, both lie in (k, k+1) with k = floor(a), and the answer is k + 1/s, s the
    // simplest rational in [1/(b - k), 1/(a - k)] = [bd/(bn - k bd), ad/(an - k ad)]. The
    // convergents p/q of the terms k follow p' = k p + p_prev (q likewise) and only grow.
    Z an, ad, bn, bd, k, rem, t, p1, p0, q1, q0;
    mpz_set(an.get(), mpq_numref(a0.mpq()));
    mpz_set(ad.get(), mpq_denref(a0.mpq()));
    mpz_set(bn.get(), mpq_numref(b0.mpq()));
    mpz_set(bd.get(), mpq_denref(b0.mpq()));
    mpz_set_ui(p1.get(), 1); // p_{-1} = 1, p_{-2} = 0, q_{-1} = 0, q_{-2} = 1
    mpz_set_ui(q0.get(), 1);
    auto push = [&](mpz_srcptr term) { // (p0, p1) <- (p1, term·p1 + p0), same for q
        mpz_addmul(p0.get(), term, p1.get());
        mpz_swap(p0.get(), p1.get());
        mpz_addmul(q0.get(), term, q1.get());
        mpz_swap(q0.get(), q1.get());
    };
    for (;;) {
        mpz_fdiv_qr(k.get(), rem.get(), an.get(), ad.get());
        if (mpz_sgn(rem.get()) == 0) break; // a is the integer k: the last term
        mpz_add_ui(t.get(), k.get(), 1);
        mpz_mul(t.get(), t.get(), bd.get());
        if (mpz_cmp(t.get(), bn.get()) <= 0) { // k + 1 <= b: the last term
            mpz_add_ui(k.get(), k.get(), 1);
            break;
        }
        push(k.get());
        if (max_den_bits >= 0 && static_cast<long>(mpz_sizeinbase(q1.get(), 2)) > max_den_bits) return false;
        // (a, b) <- (bd/(bn - k bd), ad/rem)
        mpz_mul(t.get(), k.get(), bd.get());
        mpz_sub(t.get(), bn.get(), t.get());
        mpz_swap(an.get(), bd.get());  // an = bd
        mpz_swap(bn.get(), ad.get());  // bn = ad
        mpz_swap(ad.get(), t.get());   // ad = bn - k bd
        mpz_swap(bd.get(), rem.get()); // bd = rem
    }
    push(k.get());
    if (max_den_bits >= 0 && static_cast<long>(mpz_sizeinbase(q1.get(), 2)) > max_den_bits) return false;
    Gmpq r;
    mpz_set(mpq_numref(r.mpq()), p1.get());
    mpz_set(mpq_denref(r.mpq()), q1.get());
    mpq_canonicalize(r.mpq()); // convergents are in lowest terms already; cheap
    out = r;
    return true;
}

// ---- Sturm sequence ----------------------------------------------------------------------------

namespace {

ZPoly zderivative(const ZPoly& p)
{
    ZPoly d;
    for (std::size_t i = 1; i < p.c.size(); ++i) d.c.push_back(p.c[i] * Gmpz(static_cast<long>(i)));
    while (!d.c.empty() && mpz_sgn(d.c.back().mpz()) == 0) d.c.pop_back();
    return d;
}

// -rem(a, b) up to a positive factor: the pseudo-remainder r = lc(b)^s·a - Q·b after s
// elimination steps equals lc(b)^s·rem(a, b), so -sign(lc(b))^s·r is a positive multiple of -rem.
ZPoly negated_remainder(const ZPoly& a, const ZPoly& b)
{
    ZPoly r = a;
    const int db = b.degree();
    const Gmpz& lb = b.c.back();
    int steps = 0;
    while (r.degree() >= db) {
        const int shift = r.degree() - db;
        const Gmpz t = r.c.back();
        for (Gmpz& c : r.c) c = c * lb;
        for (int j = 0; j <= db; ++j) r.c[static_cast<std::size_t>(shift + j)] -= t * b.c[static_cast<std::size_t>(j)];
        r.c.pop_back(); // exactly zero
        while (!r.c.empty() && mpz_sgn(r.c.back().mpz()) == 0) r.c.pop_back();
        ++steps;
    }
    // next = -sign(lb)^steps · r: a negation unless lb < 0 with an odd number of steps.
    const bool flip = !(mpz_sgn(lb.mpz()) < 0 && steps % 2 == 1);
    if (flip)
        for (Gmpz& c : r.c) c = -c;
    remove_content(r);
    return r;
}

} // namespace

SturmSequence::SturmSequence(const ZPoly& f)
{
    seq_.push_back(f);
    seq_.push_back(zderivative(f));
    remove_content(seq_.back());
    while (seq_.back().degree() > 0) {
        ZPoly next = negated_remainder(seq_[seq_.size() - 2], seq_.back());
        if (next.c.empty()) return; // gcd(f, f') = seq_.back(), of positive degree
        seq_.push_back(std::move(next));
    }
    square_free_ = seq_.back().degree() == 0;
}

int SturmSequence::variations(const Gmpq& x) const
{
    int v = 0, prev = 0;
    for (const ZPoly& p : seq_) {
        const int s = sign_at(p, x);
        if (s == 0) continue;
        if (prev != 0 && s != prev) ++v;
        prev = s;
    }
    return v;
}

int SturmSequence::variations_at_infinity(int side) const
{
    int v = 0, prev = 0;
    for (const ZPoly& p : seq_) {
        const int s = sign_at_infinity(p, side);
        if (s == 0) continue;
        if (prev != 0 && s != prev) ++v;
        prev = s;
    }
    return v;
}

// ---- root finder -------------------------------------------------------------------------------

namespace {
QPoly trimmed(QPoly p)
{
    trim(p);
    if (degree(p) < 1) throw std::invalid_argument("rayproof::oracle: RealRootFinder needs a non-constant polynomial");
    return p;
}
} // namespace

RealRootFinder::RealRootFinder(const QPoly& p) : p_(trimmed(p))
{
    auto rp = std::make_shared<RootPoly>();
    rp->h = integer_multiple(p_);
    sturm_ = SturmSequence(rp->h);
    if (!sturm_.square_free()) {
        // Multiple roots (tangent rays): h = p / gcd(p, p'), whose chain ends in a constant.
        square_free_ = false;
        rp->h = integer_multiple(square_free(p_));
        sturm_ = SturmSequence(rp->h);
        if (!sturm_.square_free()) throw std::logic_error("rayproof::oracle: square-free part with a multiple root");
    }
    const std::vector<Gmpz>& c = rp->h.c;
    upper_exp_ = fujiwara_exp(c);
    // Non-zero roots: the reversed polynomial of h / t^m (m = multiplicity of the root 0) has
    // the reciprocal roots; its bound 2^U gives |t| > 2^-U.
    std::size_t m = 0;
    while (m < c.size() && mpz_sgn(c[m].mpz()) == 0) ++m;
    std::vector<Gmpz> rev(c.rbegin(), c.rend() - static_cast<std::ptrdiff_t>(m));
    lower_exp_ = rev.size() > 1 ? -fujiwara_exp(rev) : 0;
    root_poly_ = std::move(rp);
}

int RealRootFinder::count(const Gmpq& a, const Gmpq& b) const
{
    return sturm_.variations(a) - sturm_.variations(b);
}

int RealRootFinder::count_all() const
{
    return sturm_.variations_at_infinity(-1) - sturm_.variations_at_infinity(1);
}

Gmpq RealRootFinder::split(const Gmpq& lo, const Gmpq& hi) const
{
    const int sl = qsign(lo), sh = qsign(hi);
    if (sl < 0 && sh > 0) return Gmpq(0);
    if (sh <= 0) return -split(-hi, -lo);
    // 0 <= lo < hi: a power of two halfway in exponent when the interval spans many binades
    // (roots of very different magnitudes are then isolated in O(log) steps), else the midpoint.
    const long eh = approx_log2(hi);
    const long el = sl == 0 ? lower_exp_ - 1 : approx_log2(lo);
    if (eh - el >= 5) {
        const Gmpq m = power_of_two(floor_div(el + eh, 2));
        if (lo < m && m < hi) return m;
    }
    return (lo + hi) / Gmpq(2);
}

bool RealRootFinder::first_root(const Gmpq& a, const Gmpq& b, Bracket& out) const
{
    // Every root lies in (-2^U, 2^U): clip (a, b] to (-2^U, 2^U] (nothing is lost).
    const Gmpq bound = power_of_two(upper_exp_);
    Gmpq lo = a < -bound ? -bound : a;
    Gmpq hi = b > bound ? bound : b;
    if (!(lo < hi)) return false;
    int vlo = sturm_.variations(lo);
    int n = vlo - sturm_.variations(hi);
    if (n <= 0) return false;
    while (n > 1) {
        const Gmpq m = split(lo, hi);
        const int vm = sturm_.variations(m);
        const int k = vlo - vm;
        if (k >= 1) {
            hi = m;
            n = k;
        } else {
            lo = m;
            vlo = vm;
        }
    }
    out.lo = lo;
    out.hi = hi;
    return true;
}

bool RealRootFinder::vanishes(const QPoly& q, const Refined& r) const
{
    if (r.exact) return sign_at(integer_multiple(q), r.lo) == 0;
    // The roots of q are roots of p, so sf(q) has at most the root of [lo, hi] there, simple.
    const ZPoly s = integer_multiple(square_free(q));
    const int a = sign_at(s, r.lo), b = sign_at(s, r.hi);
    if (a == 0 || b == 0) throw std::logic_error("rayproof::oracle: a root of a factor at a bracket end");
    return a != b;
}

bool RealRootFinder::approximate(const Gmpq& lo0, const Gmpq& hi0, int below, Gmpq& out) const
{
    const ZPoly& h = root_poly_->h;
    Gmpq lo = lo0, hi = hi0; // heuristic bracket (MPFR signs)
    Gmpq x = split(lo, hi);
    mpfr_prec_t prec = 64;
    F step(1024), prev(1024);
    bool have_prev = false;
    for (int it = 0; it < 300; ++it) {
        Gmpq xn;
        int fs = 0;
        const bool ok = newton_step(h, prec, x, xn, step.get(), &fs);
        // The MPFR sign of h(x) narrows the bracket only while the step is far above the
        // rounding noise of this precision (near the root the sign is not trustworthy).
        if (ok && qsign(x) != 0 && !mpfr_zero_p(step.get()) &&
            static_cast<long>(mpfr_get_exp(step.get())) > approx_log2(x) - static_cast<long>(prec) + 24) {
            if (fs == below)
                lo = x;
            else if (fs != 0)
                hi = x;
        }
        const bool inside = ok && lo < xn && xn < hi;
        bool slow = false;
        if (inside && have_prev) {
            mpfr_mul_2si(prev.get(), prev.get(), -1, MPFR_RNDN);
            slow = mpfr_cmpabs(step.get(), prev.get()) > 0; // not even halving: stagnation or no convergence
        }
        if (!inside) {
            if (!(lo < hi)) return false;
            x = split(lo, hi);
            have_prev = false;
            continue;
        }
        x = xn;
        if (qsign(x) == 0) return false;
        // Quadratic convergence: after a step s the error is about C·s². At precision p the step
        // has done its work once |s| <= 2^-(p/2 + 8)|x|; then the precision doubles (64, 128,
        // 256, 320); at 320 bits |s| <= 2^-120 |x| leaves an error far below the certification
        // radius 2^-214 |x| unless C is huge (close roots), which the certification catches.
        const long e = approx_log2(x);
        const long es = mpfr_zero_p(step.get()) ? LONG_MIN : static_cast<long>(mpfr_get_exp(step.get()));
        const long need = prec >= 320 ? 120 : static_cast<long>(prec) / 2 + 8;
        // At low precision a step that stops halving once below 2^-40 |x| is rounding noise.
        const bool noise = slow && prec < 320 && es <= e - 1 - 40;
        if (es == LONG_MIN || es <= e - 1 - need || noise) {
            if (prec >= 320) {
                out = x;
                return true;
            }
            prec = std::min<mpfr_prec_t>(2 * prec, 320);
            have_prev = false;
            continue;
        }
        if (slow && prec >= 320 && es <= e - 1 - 40) return false; // the noise floor: not accurate enough
        mpfr_set(prev.get(), step.get(), MPFR_RNDN);
        have_prev = true;
    }
    return false;
}

Gmpq coarsest_dyadic(const Gmpq& lo, const Gmpq& hi)
{
    if (qsign(lo) < 0) return -coarsest_dyadic(-hi, -lo);
    // 0 < lo < hi, both dyadic: lo = L/2^E, hi = H/2^E. The largest j with a multiple of 2^j in
    // [L, H]: P(j) = ceil(L/2^j)·2^j <= H is monotone in j, true at j = 0, false past log2 H.
    const mpz_srcptr dl = mpq_denref(lo.mpq()), dh = mpq_denref(hi.mpq());
    if (mpz_popcount(dl) != 1 || mpz_popcount(dh) != 1) return lo; // not dyadic: no candidate
    const mp_bitcnt_t el = mpz_scan1(dl, 0), eh = mpz_scan1(dh, 0), E = std::max(el, eh);
    Z L, H, m;
    mpz_mul_2exp(L.get(), mpq_numref(lo.mpq()), E - el);
    mpz_mul_2exp(H.get(), mpq_numref(hi.mpq()), E - eh);
    auto holds = [&](mp_bitcnt_t j) {
        mpz_cdiv_q_2exp(m.get(), L.get(), j);
        mpz_mul_2exp(m.get(), m.get(), j);
        return mpz_cmp(m.get(), H.get()) <= 0;
    };
    mp_bitcnt_t a = 0, b = mpz_sizeinbase(H.get(), 2) + 1;
    while (b - a > 1) {
        const mp_bitcnt_t mid = a + (b - a) / 2;
        if (holds(mid))
            a = mid;
        else
            b = mid;
    }
    mpz_cdiv_q_2exp(m.get(), L.get(), a);
    mpz_mul_2exp(m.get(), m.get(), a);
    Gmpq c;
    mpq_set_z(c.mpq(), m.get());
    mpq_div_2exp(c.mpq(), c.mpq(), E);
    return c;
}

Refined RealRootFinder::refine(const Bracket& bracket) const
{
    const ZPoly& h = root_poly_->h;
    Refined out;
    Gmpq lo = bracket.lo, hi = bracket.hi;
    bool found = false;
    auto set_exact = [&](const Gmpq& x) {
        out.lo = out.hi = x;
        out.exact = true;
        found = true;
    };
    const int shi = sign_at(h, hi);
    const int below = -shi; // the sign of h on (lo, root): h has one simple root in (lo, hi]
    bool lo_is_root = false;
    if (shi == 0)
        set_exact(hi);
    else
        lo_is_root = sign_at(h, lo) == 0;
    // Classifies an interior point by its exact sign.
    auto probe = [&](const Gmpq& x) {
        const int s = sign_at(h, x);
        if (s == 0)
            set_exact(x);
        else if (s == below) {
            lo = x;
            lo_is_root = false;
        } else
            hi = x;
    };
    auto done = [&] { return found || (!lo_is_root && narrow(lo, hi)); };

    if (!found && qsign(lo) < 0 && qsign(hi) > 0) probe(Gmpq(0));

    // Fast path: an unverified approximation (MPFR Newton with precision doubling, safeguarded
    // by MPFR signs only), then two exact signs at x ∓ δ, δ ~ 2^-214 |x|, certify the bracket.
    if (!done()) {
        Gmpq x;
        if (approximate(lo, hi, below, x) && qsign(x) != 0) {
            const Gmpq delta = power_of_two(approx_log2(x) - 214);
            const Gmpq a = x - delta, b = x + delta;
            if (lo < a) probe(a);
            if (!found && b < hi) probe(b);
        }
    }

    // Safeguarded Newton at 320 and then 1024 bits; every iterate is classified exactly.
    for (const mpfr_prec_t prec : {mpfr_prec_t(320), mpfr_prec_t(1024)}) {
        if (done()) break;
        Gmpq x = split(lo, hi);
        probe(x);
        F step(prec), prev(prec);
        bool have_prev = false;
        for (int it = 0; it < 100 && !done(); ++it) {
            Gmpq xn;
            bool accept = newton_step(h, prec, x, xn, step.get()) && lo < xn && xn < hi;
            if (accept && have_prev) {
                mpfr_mul_2si(prev.get(), prev.get(), -1, MPFR_RNDN);
                accept = mpfr_cmpabs(step.get(), prev.get()) <= 0;
            }
            if (!accept) {
                xn = split(lo, hi);
                have_prev = false;
            } else {
                mpfr_set(prev.get(), step.get(), MPFR_RNDN);
                have_prev = true;
            }
            probe(xn);
            x = xn;
            if (done()) break;
            if (accept && qsign(x) != 0) {
                // Converged: |step| <= 2^-225 |x|. Certify [x - δ, x + δ], δ ~ 2^-214 |x|.
                const long ex = static_cast<long>(mpfr_get_exp(step.get()));
                const long e = approx_log2(x);
                if (mpfr_zero_p(step.get()) || ex <= e - 227) {
                    const Gmpq delta = power_of_two(e - 214);
                    const Gmpq a = x - delta, b = x + delta;
                    if (lo < a) probe(a);
                    if (!found && b < hi) probe(b);
                    break;
                }
            }
        }
    }
    // Exact-sign bisection: always converges (the bracket halves, or shrinks geometrically).
    while (!done()) probe(split(lo, hi));

    if (!found) {
        // No power of two strictly inside (at most one can be, the interval being narrow).
        if (qsign(lo) > 0) {
            const Gmpq p = power_of_two(floor_log2(hi));
            if (lo < p && p < hi) probe(p);
        } else {
            const Gmpq p = -power_of_two(floor_log2(lo));
            if (lo < p && p < hi) probe(p);
        }
    }
    if (!found) {
        // A dyadic root with fewer than ~200 significant bits is the coarsest dyadic of its
        // enclosure (two multiples of 2^j inside would put a multiple of 2^(j+1) inside).
        const Gmpq c = coarsest_dyadic(lo, hi);
        if (lo < c && c < hi && sign_at(h, c) == 0) set_exact(c);
    }
    if (!found) {
        // A rational root p/q with q < 2^64 and |t*| < 2^80 is the simplest rational of its
        // enclosure (another rational r/s with s <= q there would be 1/(qs) >= 2^-128 away, more
        // than the width 2^-210 |t*|).
        Gmpq q;
        if (simplest_rational(lo, hi, q, 64) && lo < q && q < hi && sign_at(h, q) == 0) set_exact(q);
    }
    if (!found) {
        out.lo = lo;
        out.hi = hi;
        out.sign_below = below;
    }
    // Multiplicity in p: the root is a root of d_k = gcd(d_{k-1}, d_{k-1}') (d_0 = p) iff its
    // multiplicity exceeds k.
    out.multiplicity = 1;
    if (square_free_) return out;
    QPoly d = p_;
    for (;;) {
        d = gcd(d, derivative(d));
        if (degree(d) < 1 || !vanishes(d, out)) break;
        ++out.multiplicity;
    }
    return out;
}

} // namespace rayproof::oracle::detail
