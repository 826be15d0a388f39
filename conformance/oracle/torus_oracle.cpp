// conformance/oracle/torus_oracle.cpp — the certified ray–torus oracle: exact quartic, Sturm
// isolation, certified refinement, exact comparisons and certified ULP errors.
//
// ---- How the reference itself is checked ---------------------------------------------------------
// The torus oracle cannot return an exact closed form (the roots of a quartic), so every claim it
// makes is either exact or carries a certificate, and the certificates are re-checked:
//  1. Algebra: g's coefficients are exact rationals of the input doubles (torus_quartic, built in
//     Mpzf). Its Sturm sequence (integer pseudo-remainders, sign-corrected) ends in a non-zero
//     constant iff g is square-free; otherwise h = g / gcd(g, g') over Q and h's sequence are used
//     (tangent rays). Signs at points are signs of integers (Σ c_i num^i den^(n-i)).
//  2. Counting: the number of distinct roots in (t_min', t_max'] is the Sturm count
//     V(t_min') - V(t_max') (exact; at a root c, V(c) = V(c+), so the half-open interval is
//     counted as such). Tests: torus_roots() isolates every root separately by Sturm bisection and
//     refines it; the number of enclosures must equal the Sturm count, the enclosures must be
//     disjoint and ascending, and each must hold one sign change of h.
//  3. Each enclosure: either an exact rational root (h(t) = 0 evaluated exactly; tests re-check
//     g(t) = 0 with independent Gmpq evaluation of the coefficients) or lo < t* < hi with
//     h(lo)·h(hi) < 0 inside an isolating interval (a sign change of a continuous function, and
//     exactly one root there by Sturm), width <= 2^-210 relative. The refinement is an MPFR
//     Newton iteration that proves nothing by itself: its result x is accepted only when the
//     exact signs of h at x ∓ 2^-214|x| differ (else: Newton with every iterate's sign exact, then
//     exact bisection). Tests re-check the signs of g at lo and hi (opposite for odd, equal for
//     even multiplicity) with their own Gmpq evaluation, and with the geometric definition in
//     MPFR at 1024 bits.
//  4. Multiplicity: the gcd chain d_k = gcd(d_{k-1}, d_{k-1}'); d_k(t*) = 0 is decided by a sign
//     change of the square-free part of d_k on [lo, hi] (its roots are roots of h, at most t*).
//     Tests: rays tangent to the tube (double roots known in closed form), spindle tori touching
//     the axis.
//  5. Closed forms: axis-aligned tori and rays along coordinate axes (roots ±(R ± r) - e, exact
//     rationals), rays parallel to the axis (roots h = ±sqrt(r² - (ρ - R)²), quadratic
//     irrationals compared exactly through compare(RootEnclosure, ExactRoot), which evaluates h
//     in Q(sqrt r)), thin tori (r = 2^-30, 2^-60: roots 2^-59 apart), scaled copies (2^±100).
//  6. Brute force: on random tori and rays, and on exact tangencies at irrational points (lines
//     in the plane h = r, where g = (a·a)(ρ² - R²)² is a square; rays parallel to the axis at
//     ρ = R ± r), the tests sample the geometric definition
//     (|q|² + R² - r²)² - 4R²(|q|² - (q·a)²/(a·a)) along (t_min', T] (T past the bounding ball)
//     in MPFR at 256 bits, trusting a sample's sign only where |value| exceeds 2^(24-p) times a
//     bound on the terms' magnitudes: between any two consecutive trusted samples of opposite
//     sign an odd-multiplicity root of the oracle must lie (so none is missed before the reported
//     first root), and tangent cases must show no sign change at all.
//  7. ULP error: ulp_error_bounds brackets the exact error by construction (directed rounding
//     of exact rational distances); tests compare it with ulp_error(ExactRoot) of the closed-form
//     roots (differences below 2^-100 ULP).
// -------------------------------------------------------------------------------------------------
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "detail/curved_poly.hpp"
#include "detail/oracle_internal.hpp"
#include "torus_oracle.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;

namespace detail {

struct RootEnclosureAccess {
    static RootEnclosure make(const Refined& r, std::shared_ptr<const RootPoly> poly)
    {
        RootEnclosure e;
        e.lo_ = r.lo;
        e.hi_ = r.hi;
        e.exact_ = r.exact;
        e.multiplicity_ = r.multiplicity;
        e.sign_below_ = r.sign_below;
        e.lo_d_ = CGAL::to_interval(r.lo).first;
        e.hi_d_ = CGAL::to_interval(r.hi).second;
        e.poly_ = std::move(poly);
        return e;
    }
    static const ZPoly* h(const RootEnclosure& e) { return e.poly_ ? &e.poly_->h : nullptr; }
    static int sign_below(const RootEnclosure& e) { return e.sign_below_; }
};

} // namespace detail

namespace {

using Access = detail::RootEnclosureAccess;

// ---- the quartic ---------------------------------------------------------------------------------

// g(t) = A·P(t)² - 4R²·W(t), A = a·a, P = |q|² + R² - r², W = A|q|² - (q·a)², q = q0 + t d.
// Ring expressions of the inputs: built in detail::Ring (Mpzf: exact, fast), then rationals.
std::array<Gmpq, 5> quartic(const RayInput& ray, const TorusInput& s)
{
    using N = detail::Ring;
    N q0[3], d[3], a[3];
    for (int k = 0; k < 3; ++k) {
        q0[k] = N(ray.origin[k]) - N(s.center[k]);
        d[k] = N(ray.direction[k]);
        a[k] = N(s.axis[k]);
    }
    auto dot = [](const N* u, const N* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
    const N u2 = dot(d, d), u1 = dot(d, q0), u0 = dot(q0, q0);
    const N big(s.major), small(s.minor);
    const N rr4 = N(4) * big * big;
    const N A = dot(a, a), ad = dot(d, a), aq = dot(q0, a);
    // P = p2 t² + p1 t + p0; W = w2 t² + w1 t + w0.
    const N p2 = u2, p1 = N(2) * u1, p0 = u0 + big * big - small * small;
    const N w2 = A * u2 - ad * ad, w1 = N(2) * (A * u1 - ad * aq), w0 = A * u0 - aq * aq;
    const N g[5] = {A * p0 * p0 - rr4 * w0, A * N(2) * p1 * p0 - rr4 * w1, A * (p1 * p1 + N(2) * p2 * p0) - rr4 * w2,
                    A * N(2) * p2 * p1, A * p2 * p2};
    std::array<Gmpq, 5> out;
    for (int i = 0; i < 5; ++i) out[static_cast<std::size_t>(i)] = detail::to_gmpq(g[i]);
    return out;
}

// ---- bounding-ball filter ------------------------------------------------------------------------

// True when the closed segment [t0, t1] provably misses the ball |q| <= R + r that holds the
// torus (on the surface (ρ - R)² + h² = r², so |q|² = ρ² + h² <= (R + r)²). Inside UpwardScope.
bool ball_miss(const RayInput& ray, const TorusInput& s, double t0, double t1)
{
    I dp[3];
    for (int k = 0; k < 3; ++k) dp[k] = I(s.center[k]) - I(ray.origin[k]);
    const double* d = ray.direction;
    const I a = CGAL::square(I(d[0])) + CGAL::square(I(d[1])) + CGAL::square(I(d[2]));
    const I b = I(d[0]) * dp[0] + I(d[1]) * dp[1] + I(d[2]) * dp[2];
    const I w0 = I(d[1]) * dp[2] - I(d[2]) * dp[1];
    const I w1 = I(d[2]) * dp[0] - I(d[0]) * dp[2];
    const I w2 = I(d[0]) * dp[1] - I(d[1]) * dp[0];
    const I rb = I(s.major) + I(s.minor);
    const I disc = a * CGAL::square(rb) - (CGAL::square(w0) + CGAL::square(w1) + CGAL::square(w2));
    const int sd = detail::certain_sign(disc);
    if (sd == -1) return true; // the line misses the ball
    if (sd == detail::uncertain && (std::isnan(disc.inf()) || std::isnan(disc.sup()))) return false;
    const I sq = CGAL::sqrt(I(std::max(0.0, disc.inf()), std::max(0.0, disc.sup())));
    const I near = (b - sq) / a, far = (b + sq) / a; // the line is in the ball for t in [near, far]
    if (std::isnan(near.inf()) || std::isnan(far.sup())) return false;
    return far.sup() <= t0 || near.inf() > t1;
}

// ---- the driver ------------------------------------------------------------------------------------

enum class Stage { done, search };

// Validity, precision check, clamp and filter; on Stage::search t0, t1 hold the clamped range.
Stage prepare(const RayInput& ray, const TorusInput& s, Precision precision, TorusAnswer& answer, double& t0,
              double& t1)
{
    detail::check_ray_precision(ray, precision);
    const double values[] = {s.center[0], s.center[1], s.center[2], s.axis[0], s.axis[1], s.axis[2], s.major, s.minor};
    detail::check_precision(values, 8, precision);
    answer = TorusAnswer{};
    if (!is_valid(s)) return Stage::done;
    switch (detail::clamp_ray(ray, precision, t0, t1)) {
    case detail::RayState::invalid: return Stage::done;
    case detail::RayState::empty: answer.verdict = CurvedVerdict::miss; return Stage::done;
    case detail::RayState::ok: break;
    }
    answer.verdict = CurvedVerdict::miss;
    bool miss = false;
    {
        detail::UpwardScope up;
        miss = ball_miss(ray, s, t0, t1);
    }
    return miss ? Stage::done : Stage::search;
}

detail::QPoly to_qpoly(const std::array<Gmpq, 5>& g)
{
    return detail::QPoly(g.begin(), g.end());
}

// ---- rounding and ULPs -----------------------------------------------------------------------------

Gmpq midpoint(const RootEnclosure& r)
{
    return r.is_exact() ? r.lower() : (r.lower() + r.upper()) / Gmpq(2);
}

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

// Round to nearest-even from an approximation y, moving y while t* lies beyond (or, for odd y,
// on) the midpoint toward a neighbour (the algorithm of exact_root.cpp, on exact compares).
template <class T>
T round_nearest(const RootEnclosure& v, T y)
{
    using L = std::numeric_limits<T>;
    const Gmpq threshold = Gmpq(double(L::max())) + detail::power_of_two(L::max_exponent - 1 - L::digits);
    const T inf = L::infinity();
    for (;;) {
        if (std::isinf(y)) {
            const int c = y > 0 ? compare(v, threshold) : -compare(v, -threshold);
            if (c >= 0) return y;
            y = y > 0 ? L::max() : -L::max();
            continue;
        }
        const T dn = std::nextafter(y, -inf), up = std::nextafter(y, inf);
        const Gmpq gy(double{y});
        const Gmpq lo_mid = std::isinf(dn) ? -threshold : (gy + Gmpq(double{dn})) / Gmpq(2);
        const Gmpq hi_mid = std::isinf(up) ? threshold : (gy + Gmpq(double{up})) / Gmpq(2);
        int c = compare(v, lo_mid);
        if (c < 0 || (c == 0 && odd_significand(y))) {
            y = dn;
            continue;
        }
        c = compare(v, hi_mid);
        if (c > 0 || (c == 0 && odd_significand(y))) {
            y = up;
            continue;
        }
        if (y == T(0)) return compare(v, Gmpq(0)) < 0 ? -T(0) : T(0);
        return y;
    }
}

// |x| / 2^e rounded to double in direction rnd (256-bit intermediate, same direction).
double scaled_abs(const Gmpq& x, long e, mpfr_rnd_t rnd)
{
    detail::Mpfr m(detail::mpfr_bits);
    const Gmpq ax = x < Gmpq(0) ? -x : x;
    mpfr_set_q(m.get(), ax.mpq(), rnd);
    mpfr_mul_2si(m.get(), m.get(), -e, rnd);
    return mpfr_get_d(m.get(), rnd);
}

} // namespace

// ---- RootEnclosure ---------------------------------------------------------------------------------

RootEnclosure::RootEnclosure() : lo_(0), hi_(0) {}

int compare(const RootEnclosure& r, const Gmpq& x)
{
    const detail::NearestScope clean;
    if (r.is_exact()) return detail::sgn(r.lower() - x);
    if (x <= r.lower()) return 1; // lower < t*
    if (x >= r.upper()) return -1;
    const int s = detail::sign_at(*Access::h(r), x);
    if (s == 0) return 0; // x is the only root of h in the enclosure
    return s == Access::sign_below(r) ? 1 : -1;
}

int compare(const RootEnclosure& r, double x)
{
    if (std::isnan(x)) throw std::invalid_argument("rayproof::oracle: compare with NaN");
    if (std::isinf(x)) return x > 0 ? -1 : 1;
    if (x < r.lower_double()) return 1;
    if (x > r.upper_double()) return -1;
    return compare(r, Gmpq(x));
}

int compare(const RootEnclosure& r, const ExactRoot& x)
{
    const detail::NearestScope clean;
    if (x.is_rational()) return compare(r, x.rational_part());
    const int lo = compare(x, ExactRoot(r.lower())); // sign of x - lower
    if (r.is_exact()) return -lo;
    if (lo <= 0) return 1;
    if (compare(x, ExactRoot(r.upper())) >= 0) return -1;
    // h(x) = P + Q·sqrt(rad) for x = c + s·sqrt(rad): Horner in Q(sqrt rad).
    const detail::ZPoly& h = *Access::h(r);
    const Gmpq& c = x.rational_part();
    const Gmpq& rad = x.radicand();
    const Gmpq s(x.sqrt_sign());
    Gmpq p(0), q(0);
    for (int i = h.degree(); i >= 0; --i) {
        // (p + q√rad)(c + s√rad) = (p c + s q rad) + (q c + s p)√rad
        const Gmpq np = p * c + s * q * rad + Gmpq(h.c[static_cast<std::size_t>(i)]);
        const Gmpq nq = q * c + s * p;
        p = np;
        q = nq;
    }
    const int sq = detail::sgn(q);
    const int sign = detail::sign_sum_sqrt(p, sq, q * q * rad);
    if (sign == 0) return 0;
    return sign == Access::sign_below(r) ? 1 : -1; // h(x) has the sign below t*: x < t*
}

bool within(const RootEnclosure& r, double candidate, double bound)
{
    const detail::NearestScope clean;
    if (std::isnan(candidate) || std::isnan(bound) || bound < 0) return false;
    if (std::isinf(bound)) return true;
    if (std::isinf(candidate)) return false;
    const Gmpq c(candidate), b(bound);
    return compare(r, c - b) >= 0 && compare(r, c + b) <= 0;
}

double to_double(const RootEnclosure& r)
{
    const detail::NearestScope clean;
    return round_nearest<double>(r, CGAL::to_double(midpoint(r)));
}

float to_float(const RootEnclosure& r)
{
    const detail::NearestScope clean;
    detail::Mpfr m(128);
    const Gmpq mid = midpoint(r);
    mpfr_set_q(m.get(), mid.mpq(), MPFR_RNDN);
    return round_nearest<float>(r, mpfr_get_flt(m.get(), MPFR_RNDN));
}

UlpBounds ulp_error_bounds(const RootEnclosure& r, double candidate, Precision precision)
{
    const detail::NearestScope clean;
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!std::isfinite(candidate)) return {inf, inf, inf};
    const bool single = precision == Precision::float32;
    const long digits = single ? 24 : 53;
    const long emin = single ? -126 : -1022;
    const Gmpq mid = midpoint(r);
    // The binade: exact for an exact root; for an enclosure, every point of (lo, hi) — t* among
    // them — has the binade of the midpoint (no power of two strictly inside, one sign).
    long k = emin - 1;
    if (detail::sgn(mid) != 0) k = detail::floor_log2(mid);
    const long ulp_exp = (k < emin ? emin : k) - digits + 1;
    const Gmpq c(candidate);
    if (r.is_exact() || (r.lower() < c && c < r.upper() && compare(r, c) == 0)) {
        const Gmpq diff = r.is_exact() ? c - r.lower() : Gmpq(0);
        if (detail::sgn(diff) == 0) return {0, 0, 0};
        return {scaled_abs(diff, ulp_exp, MPFR_RNDD), std::max(scaled_abs(diff, ulp_exp, MPFR_RNDN), 0x1p-1074),
                scaled_abs(diff, ulp_exp, MPFR_RNDU)};
    }
    // |c - t*| lies between the distances from c to the nearest and the farthest end.
    const Gmpq dl = c - r.lower(), dh = c - r.upper();
    Gmpq dmin(0), dmax;
    if (detail::sgn(dh) >= 0) { // c >= hi
        dmin = dh;
        dmax = dl;
    } else if (detail::sgn(dl) <= 0) { // c <= lo
        dmin = -dl;
        dmax = -dh;
    } else {
        dmax = dl > -dh ? dl : -dh;
    }
    UlpBounds out;
    out.lower = scaled_abs(dmin, ulp_exp, MPFR_RNDD);
    out.upper = scaled_abs(dmax, ulp_exp, MPFR_RNDU);
    out.value = scaled_abs(c - mid, ulp_exp, MPFR_RNDN);
    if (out.value == 0) out.value = 0x1p-1074; // c != t*: never report 0
    return out;
}

double ulp_error(const RootEnclosure& r, double candidate, Precision precision)
{
    return ulp_error_bounds(r, candidate, precision).value;
}

std::string describe(const RootEnclosure& r)
{
    const detail::NearestScope clean;
    std::ostringstream os;
    detail::Mpfr m(detail::mpfr_bits);
    const Gmpq mid = midpoint(r);
    mpfr_set_q(m.get(), mid.mpq(), MPFR_RNDN);
    char* text = nullptr;
    if (mpfr_asprintf(&text, "%.30Re", m.get()) >= 0 && text) {
        os << text;
        mpfr_free_str(text);
    }
    if (r.is_exact()) {
        os << " (exact";
    } else {
        const Gmpq w = r.upper() - r.lower();
        os << " (enclosure width 2^" << detail::floor_log2(w);
    }
    os << ", multiplicity " << r.multiplicity() << ")";
    return os.str();
}

// ---- torus -----------------------------------------------------------------------------------------

bool is_valid(const TorusInput& s)
{
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(s.center[k]) || !std::isfinite(s.axis[k])) return false;
    const bool axis = s.axis[0] != 0.0 || s.axis[1] != 0.0 || s.axis[2] != 0.0;
    return axis && std::isfinite(s.major) && std::isfinite(s.minor) && s.major > 0.0 && s.minor > 0.0;
}

std::array<Gmpq, 5> torus_quartic(const RayInput& ray, const TorusInput& s)
{
    const detail::NearestScope clean;
    const double values[] = {ray.origin[0],    ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1],
                             ray.direction[2], s.center[0],   s.center[1],   s.center[2],      s.axis[0],
                             s.axis[1],        s.axis[2],     s.major,       s.minor};
    for (double v : values)
        if (!std::isfinite(v)) throw std::invalid_argument("rayproof::oracle: torus_quartic of non-finite values");
    return quartic(ray, s);
}

CurvedVerdict classify_torus(const RayInput& ray, const TorusInput& s, Precision precision)
{
    const detail::NearestScope clean;
    TorusAnswer answer;
    double t0 = 0, t1 = 0;
    if (prepare(ray, s, precision, answer, t0, t1) == Stage::done) return answer.verdict;
    const detail::RealRootFinder finder(to_qpoly(quartic(ray, s)));
    return finder.count(Gmpq(t0), Gmpq(t1)) > 0 ? CurvedVerdict::hit : CurvedVerdict::miss;
}

TorusAnswer solve_torus(const RayInput& ray, const TorusInput& s, Precision precision)
{
    const detail::NearestScope clean;
    TorusAnswer answer;
    double t0 = 0, t1 = 0;
    if (prepare(ray, s, precision, answer, t0, t1) == Stage::done) return answer;
    const detail::RealRootFinder finder(to_qpoly(quartic(ray, s)));
    const Gmpq a(t0), b(t1);
    answer.real_roots = finder.count_all();
    answer.roots_in_range = finder.count(a, b);
    if (answer.roots_in_range == 0) return answer;
    detail::Bracket bracket;
    if (!finder.first_root(a, b, bracket))
        throw std::logic_error("rayproof::oracle: Sturm count and isolation disagree");
    answer.t = Access::make(finder.refine(bracket), finder.root_poly());
    answer.tangent = answer.t.multiplicity() % 2 == 0;
    answer.verdict = CurvedVerdict::hit;
    return answer;
}

std::vector<RootEnclosure> torus_roots(const RayInput& ray, const TorusInput& s, Precision precision)
{
    const detail::NearestScope clean;
    std::vector<RootEnclosure> out;
    TorusAnswer answer;
    double t0 = 0, t1 = 0;
    if (prepare(ray, s, precision, answer, t0, t1) == Stage::done) return out;
    const detail::RealRootFinder finder(to_qpoly(quartic(ray, s)));
    Gmpq a(t0);
    const Gmpq b(t1);
    detail::Bracket bracket;
    while (a < b && finder.first_root(a, b, bracket)) {
        out.push_back(Access::make(finder.refine(bracket), finder.root_poly()));
        a = bracket.hi; // (lo, hi] held exactly this root: the next one is in (hi, b]
    }
    return out;
}

} // namespace rayproof::oracle
