// conformance/oracle/quadric_oracle.cpp — exact classification of ray–quadric cases: the
// quadratic f(e + t d) = A t² + 2 B t + C of each shape, built once in interval arithmetic (the
// filter) and, when the filter does not decide or a root is needed, in Gmpq (exact).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "detail/oracle_internal.hpp"
#include "quadric_oracle.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;
using detail::sgn;

namespace {

// ---- the quadratic of each shape, generic over the number type (Gmpq: exact; I: enclosure) ----
//
// The same expressions serve both types; as reals they are equal to the definitions of
// quadric_oracle.hpp. Cross-product (Lagrange) forms are used for the axial shapes because they
// are both exact identities and far tighter in interval arithmetic than |q|²(a·a) - (q·a)².

template <class N>
struct Coeffs {
    N A, B, C;
    bool ext = false;
    N alpha, beta, gamma;
};

template <class N>
void cross(const N u[3], const N v[3], N out[3])
{
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

template <class N>
N dot(const N u[3], const N v[3])
{
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

template <class N>
Coeffs<N> quadric_coeffs(const RayInput& ray, const QuadricInput& s)
{
    const N q[3][3] = {{N(s.qxx), N(s.qxy), N(s.qxz)}, {N(s.qxy), N(s.qyy), N(s.qyz)}, {N(s.qxz), N(s.qyz), N(s.qzz)}};
    const N e[3] = {N(ray.origin[0]), N(ray.origin[1]), N(ray.origin[2])};
    const N d[3] = {N(ray.direction[0]), N(ray.direction[1]), N(ray.direction[2])};
    const N b[3] = {N(s.b[0]), N(s.b[1]), N(s.b[2])};
    N qe[3], qd[3], qeb[3];
    for (int i = 0; i < 3; ++i) {
        qe[i] = q[i][0] * e[0] + q[i][1] * e[1] + q[i][2] * e[2];
        qd[i] = q[i][0] * d[0] + q[i][1] * d[1] + q[i][2] * d[2];
        qeb[i] = qe[i] + b[i];
    }
    Coeffs<N> k;
    k.A = dot(d, qd);                             // dᵀQd
    k.B = dot(d, qeb);                            // dᵀ(Qe + b)
    k.C = dot(e, qe) + N(2) * dot(b, e) + N(s.c); // f(e)
    return k;
}

// Cylinder (cone = false): f = |q × a|² - r²(a·a).
// Cone (cone = true): f = (a·a)|q × a|² - (rb(a·a) + Δ(q·a))².
// q = q0 + t d with q0 = e - base; extent 0 <= q·a <= a·a.
template <class N>
Coeffs<N> axial_coeffs(const RayInput& ray, const double base[3], const N a[3], const N& rb, const N& delta, bool cone,
                       bool extent)
{
    const N d[3] = {N(ray.direction[0]), N(ray.direction[1]), N(ray.direction[2])};
    const N q0[3] = {N(ray.origin[0]) - N(base[0]), N(ray.origin[1]) - N(base[1]), N(ray.origin[2]) - N(base[2])};
    N dxa[3], qxa[3];
    cross(d, a, dxa);
    cross(q0, a, qxa);
    const N aa = dot(a, a);
    const N dd2 = dot(dxa, dxa), dq2 = dot(dxa, qxa), qq2 = dot(qxa, qxa);
    const N qa = dot(q0, a), da = dot(d, a);
    Coeffs<N> k;
    if (!cone) {
        k.A = dd2;
        k.B = dq2;
        k.C = qq2 - rb * rb * aa;
    } else {
        const N l0 = rb * aa + delta * qa;
        const N l1 = delta * da;
        k.A = aa * dd2 - l1 * l1;
        k.B = aa * dq2 - l0 * l1;
        k.C = aa * qq2 - l0 * l0;
    }
    k.ext = extent;
    if (extent) {
        k.alpha = qa;
        k.beta = da;
        k.gamma = aa;
    }
    return k;
}

template <class N>
Coeffs<N> cylinder_coeffs(const RayInput& ray, const CylinderInput& c)
{
    const N a[3] = {N(c.axis[0]), N(c.axis[1]), N(c.axis[2])};
    return axial_coeffs<N>(ray, c.base, a, N(c.radius), N(0), false, c.finite);
}

template <class N>
Coeffs<N> cone_coeffs(const RayInput& ray, const ConeInput& c)
{
    // a = apex - base: exact in Gmpq; an enclosure in I.
    const N a[3] = {N(c.apex[0]) - N(c.base[0]), N(c.apex[1]) - N(c.base[1]), N(c.apex[2]) - N(c.base[2])};
    return axial_coeffs<N>(ray, c.base, a, N(c.base_radius), N(c.apex_radius) - N(c.base_radius), true, true);
}

// f = Σ w_i (q_i)² - r0² r1² r2², w_i = Π_{j≠i} r_j² (the definition times r0² r1² r2² > 0).
template <class N>
Coeffs<N> ellipsoid_coeffs(const RayInput& ray, const EllipsoidInput& s)
{
    const N r2[3] = {N(s.radii[0]) * N(s.radii[0]), N(s.radii[1]) * N(s.radii[1]), N(s.radii[2]) * N(s.radii[2])};
    const N w[3] = {r2[1] * r2[2], r2[0] * r2[2], r2[0] * r2[1]};
    Coeffs<N> k;
    k.A = N(0);
    k.B = N(0);
    k.C = N(0);
    for (int i = 0; i < 3; ++i) {
        const N di(ray.direction[i]);
        const N qi = N(ray.origin[i]) - N(s.center[i]);
        k.A += w[i] * di * di;
        k.B += w[i] * di * qi;
        k.C += w[i] * qi * qi;
    }
    k.C -= w[0] * r2[0];
    return k;
}

// ---- interval filter ----------------------------------------------------------------------------

constexpr int filter_uncertain = -1;

// Position of an enclosure of the extent value v = α + β t against [0, γ]: +1 inside, 0 outside,
// filter_uncertain.
int extent_filter(const Coeffs<I>& k, const I& root)
{
    const I v = k.alpha + k.beta * root;
    const I w = v - k.gamma;
    if (std::isnan(v.inf()) || std::isnan(v.sup()) || std::isnan(w.inf()) || std::isnan(w.sup()))
        return filter_uncertain;
    if (v.sup() < 0 || w.inf() > 0) return 0;
    if (v.inf() >= 0 && w.sup() <= 0) return 1;
    return filter_uncertain;
}

// The verdict from the enclosures alone, or filter_uncertain: returns the index (0 or 1) of the
// hit root, 2 for a certain miss. Requires A and B² - AC of certain non-zero sign (else
// uncertain), so the roots are distinct and given by the quadratic formula. Inside UpwardScope.
int filter_decide(const Coeffs<I>& k, double t0, double t1)
{
    const int sa = detail::certain_sign(k.A);
    if (sa != 1 && sa != -1) return filter_uncertain;
    const I disc = CGAL::square(k.B) - k.A * k.C;
    const int sd = detail::certain_sign(disc);
    if (sd == -1) return 2;
    if (sd != 1) return filter_uncertain;
    const I sq = CGAL::sqrt(disc);
    I minus = (-k.B - sq) / k.A; // (-B - sqrt D)/A
    I plus = (-k.B + sq) / k.A;  // (-B + sqrt D)/A
    // Press et al., Numerical Recipes §5.6: with q = -(B + sign(B) sqrt D) the roots are q/A and
    // C/q without cancellation; both enclosures hold, so their intersection does.
    const int sb = detail::certain_sign(k.B);
    if (sb == 1 || sb == -1) {
        const I q = sb > 0 ? -(k.B + sq) : sq - k.B;
        if (detail::certain_sign(q) == -sb) {
            const I alt = k.C / q;
            I& other = sb > 0 ? plus : minus;
            if (!std::isnan(alt.inf()) && !std::isnan(alt.sup())) {
                const double lo = std::max(other.inf(), alt.inf()), hi = std::min(other.sup(), alt.sup());
                if (lo <= hi) other = I(lo, hi);
            }
        }
    }
    const I roots[2] = {sa > 0 ? minus : plus, sa > 0 ? plus : minus}; // ascending
    for (int i = 0; i < 2; ++i) {
        const int above0 = detail::above(roots[i], t0), above1 = detail::above(roots[i], t1);
        if (above0 == -1 || above1 == 1) continue; // certainly outside (t0, t1]
        if (above0 == 0 || above1 == 0) return filter_uncertain;
        if (k.ext) {
            const int in = extent_filter(k, roots[i]);
            if (in == filter_uncertain) return filter_uncertain;
            if (in == 0) continue;
        }
        return i;
    }
    return 2;
}

// ---- exact decision ------------------------------------------------------------------------------

// The real roots of the exact quadratic, ascending.
struct ExactRoots {
    int n = 0;
    ExactRoot r[2];
    int slope[2] = {0, 0};
    bool tangent = false;
    bool in_surface = false;
};

ExactRoots exact_roots(const Coeffs<Gmpq>& k)
{
    ExactRoots out;
    const int sa = sgn(k.A);
    if (sa == 0) {
        const int sb = sgn(k.B);
        if (sb == 0) {
            out.in_surface = sgn(k.C) == 0;
            return out;
        }
        out.n = 1;
        out.r[0] = ExactRoot(-k.C / (Gmpq(2) * k.B)); // 2Bt + C = 0
        out.slope[0] = sb;                            // f' = 2B
        return out;
    }
    const Gmpq disc = k.B * k.B - k.A * k.C;
    const int sd = sgn(disc);
    if (sd < 0) return out;
    const Gmpq x = -k.B / k.A;
    if (sd == 0) {
        out.n = 1;
        out.r[0] = ExactRoot(x);
        out.tangent = true;
        return out;
    }
    // (-B ± sqrt D)/A = x ± sgn(A)·sqrt(D/A²): ascending x - sqrt(r), x + sqrt(r).
    const Gmpq r = disc / (k.A * k.A);
    out.n = 2;
    out.r[0] = ExactRoot::quadratic(x, -1, r);
    out.r[1] = ExactRoot::quadratic(x, 1, r);
    // f'(x ± sqrt r)/2 = A(x ± sqrt r) + B = ±A·sqrt(r).
    out.slope[0] = -sa;
    out.slope[1] = sa;
    return out;
}

// Exact sign of α + β·root - bound.
int sign_affine(const Coeffs<Gmpq>& k, const ExactRoot& root, const Gmpq& bound)
{
    const Gmpq p = k.alpha + k.beta * root.rational_part() - bound;
    if (root.is_rational()) return sgn(p);
    const int sb = sgn(k.beta);
    return detail::sign_sum_sqrt(p, root.sqrt_sign() * sb, k.beta * k.beta * root.radicand());
}

bool in_extent(const Coeffs<Gmpq>& k, const ExactRoot& root)
{
    if (!k.ext) return true;
    return sign_affine(k, root, Gmpq(0)) >= 0 && sign_affine(k, root, k.gamma) <= 0;
}

void exact_decide(const Coeffs<Gmpq>& k, double t0, double t1, QuadricAnswer& answer)
{
    const ExactRoots roots = exact_roots(k);
    answer.in_surface = roots.in_surface;
    answer.verdict = CurvedVerdict::miss;
    for (int i = 0; i < roots.n; ++i) {
        const ExactRoot& r = roots.r[i];
        if (compare(r, t0) <= 0 || compare(r, t1) > 0) continue;
        if (!in_extent(k, r)) continue;
        answer.verdict = CurvedVerdict::hit;
        answer.t = r;
        answer.root_index = i;
        answer.tangent = roots.tangent;
        answer.slope = roots.slope[i];
        return;
    }
}

// ---- the common driver ---------------------------------------------------------------------------

// Validity, precision check and clamp: false (with the verdict) when no root search is needed.
bool prepare(const RayInput& ray, bool shape_valid, const double* values, int n, Precision precision,
             CurvedVerdict& verdict, double& t0, double& t1)
{
    detail::check_ray_precision(ray, precision);
    detail::check_precision(values, n, precision);
    if (!shape_valid) {
        verdict = CurvedVerdict::invalid;
        return false;
    }
    switch (detail::clamp_ray(ray, precision, t0, t1)) {
    case detail::RayState::invalid: verdict = CurvedVerdict::invalid; return false;
    case detail::RayState::empty: verdict = CurvedVerdict::miss; return false;
    case detail::RayState::ok: break;
    }
    return true;
}

// solve (want_root) or classify for one shape. IC builds the interval coefficients, EC the exact.
template <class IC, class EC>
QuadricAnswer run(const RayInput& ray, bool shape_valid, const double* values, int n, Precision precision,
                  bool want_root, IC&& interval_coeffs, EC&& exact_coeffs)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    QuadricAnswer answer;
    double t0 = 0, t1 = 0;
    if (!prepare(ray, shape_valid, values, n, precision, answer.verdict, t0, t1)) return answer;
    int decided = filter_uncertain;
    {
        detail::UpwardScope up;
        decided = filter_decide(interval_coeffs(), t0, t1);
    }
    if (decided == 2) {
        answer.verdict = CurvedVerdict::miss;
        return answer;
    }
    if (decided != filter_uncertain && !want_root) {
        answer.verdict = CurvedVerdict::hit;
        answer.root_index = decided;
        return answer;
    }
    const Coeffs<Gmpq> k = exact_coeffs();
    if (decided == filter_uncertain) {
        exact_decide(k, t0, t1, answer);
        return answer;
    }
    // The filter proved: A != 0, B² > AC, root `decided` is the first in (t0, t1] and extent.
    const ExactRoots roots = exact_roots(k);
    if (roots.n != 2) throw std::logic_error("rayproof::oracle: quadric filter and exact roots disagree");
    answer.verdict = CurvedVerdict::hit;
    answer.t = roots.r[decided];
    answer.root_index = decided;
    answer.slope = roots.slope[decided];
    return answer;
}

bool finite3(const double v[3])
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
bool nonzero3(const double v[3])
{
    return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0;
} // -0 == 0

void require_finite(const double* v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) throw std::invalid_argument("rayproof::oracle: ray_quadratic of non-finite values");
}

void require_finite_ray(const RayInput& ray)
{
    require_finite(ray.origin, 3);
    require_finite(ray.direction, 3);
}

RayQuadratic to_public(const Coeffs<Gmpq>& k)
{
    RayQuadratic q;
    q.a = k.A;
    q.b = k.B;
    q.c = k.C;
    q.has_extent = k.ext;
    if (k.ext) {
        q.alpha = k.alpha;
        q.beta = k.beta;
        q.gamma = k.gamma;
    }
    return q;
}

struct Values {
    double v[10];
    int n;
};

Values values_of(const QuadricInput& s)
{
    return {{s.qxx, s.qyy, s.qzz, s.qxy, s.qxz, s.qyz, s.b[0], s.b[1], s.b[2], s.c}, 10};
}
Values values_of(const CylinderInput& s)
{
    return {{s.base[0], s.base[1], s.base[2], s.axis[0], s.axis[1], s.axis[2], s.radius}, 7};
}
Values values_of(const ConeInput& s)
{
    return {{s.base[0], s.base[1], s.base[2], s.base_radius, s.apex[0], s.apex[1], s.apex[2], s.apex_radius}, 8};
}
Values values_of(const EllipsoidInput& s)
{
    return {{s.center[0], s.center[1], s.center[2], s.radii[0], s.radii[1], s.radii[2]}, 6};
}

} // namespace

// ---- validity ------------------------------------------------------------------------------------

bool is_valid(const QuadricInput& s)
{
    const Values v = values_of(s);
    for (int i = 0; i < v.n; ++i)
        if (!std::isfinite(v.v[i])) return false;
    for (int i = 0; i < 9; ++i) // Q = 0 and b = 0: f is the constant c
        if (v.v[i] != 0.0) return true;
    return false;
}

bool is_valid(const CylinderInput& c)
{
    return finite3(c.base) && finite3(c.axis) && nonzero3(c.axis) && std::isfinite(c.radius) && c.radius > 0.0;
}

bool is_valid(const ConeInput& c)
{
    const bool finite =
        finite3(c.base) && finite3(c.apex) && std::isfinite(c.base_radius) && std::isfinite(c.apex_radius);
    if (!finite) return false;
    const bool axis = c.apex[0] != c.base[0] || c.apex[1] != c.base[1] || c.apex[2] != c.base[2];
    return axis && c.base_radius >= 0.0 && c.apex_radius >= 0.0 && (c.base_radius > 0.0 || c.apex_radius > 0.0);
}

bool is_valid(const EllipsoidInput& e)
{
    return finite3(e.center) && finite3(e.radii) && e.radii[0] > 0.0 && e.radii[1] > 0.0 && e.radii[2] > 0.0;
}

// ---- exact quadratics ---------------------------------------------------------------------------

RayQuadratic ray_quadratic(const RayInput& ray, const QuadricInput& s)
{
    const detail::NearestScope clean;
    require_finite_ray(ray);
    const Values v = values_of(s);
    require_finite(v.v, v.n);
    return to_public(quadric_coeffs<Gmpq>(ray, s));
}

RayQuadratic ray_quadratic(const RayInput& ray, const CylinderInput& s)
{
    const detail::NearestScope clean;
    require_finite_ray(ray);
    const Values v = values_of(s);
    require_finite(v.v, v.n);
    return to_public(cylinder_coeffs<Gmpq>(ray, s));
}

RayQuadratic ray_quadratic(const RayInput& ray, const ConeInput& s)
{
    const detail::NearestScope clean;
    require_finite_ray(ray);
    const Values v = values_of(s);
    require_finite(v.v, v.n);
    return to_public(cone_coeffs<Gmpq>(ray, s));
}

RayQuadratic ray_quadratic(const RayInput& ray, const EllipsoidInput& s)
{
    const detail::NearestScope clean;
    require_finite_ray(ray);
    const Values v = values_of(s);
    require_finite(v.v, v.n);
    return to_public(ellipsoid_coeffs<Gmpq>(ray, s));
}

// ---- entry points -------------------------------------------------------------------------------

namespace {

// The exact coefficients are ring expressions of the input doubles: built in detail::Ring (Mpzf,
// exact and much faster than Gmpq for sums of products), converted to rationals once.
Coeffs<Gmpq> to_gmpq(const Coeffs<detail::Ring>& k)
{
    Coeffs<Gmpq> q;
    q.A = detail::to_gmpq(k.A);
    q.B = detail::to_gmpq(k.B);
    q.C = detail::to_gmpq(k.C);
    q.ext = k.ext;
    if (k.ext) {
        q.alpha = detail::to_gmpq(k.alpha);
        q.beta = detail::to_gmpq(k.beta);
        q.gamma = detail::to_gmpq(k.gamma);
    }
    return q;
}

// The entry points of one shape: Coeffs<N>(ray, shape) for N = I and detail::Ring.
template <class Shape, class Build>
QuadricAnswer entry(const RayInput& ray, const Shape& s, Precision precision, bool want_root, Build build)
{
    const Values v = values_of(s);
    return run(
        ray, is_valid(s), v.v, v.n, precision, want_root, [&] { return build(ray, s, I()); },
        [&] { return to_gmpq(build(ray, s, detail::Ring())); });
}

struct QuadricBuild {
    template <class N>
    Coeffs<N> operator()(const RayInput& r, const QuadricInput& s, const N&) const
    {
        return quadric_coeffs<N>(r, s);
    }
};
struct CylinderBuild {
    template <class N>
    Coeffs<N> operator()(const RayInput& r, const CylinderInput& s, const N&) const
    {
        return cylinder_coeffs<N>(r, s);
    }
};
struct ConeBuild {
    template <class N>
    Coeffs<N> operator()(const RayInput& r, const ConeInput& s, const N&) const
    {
        return cone_coeffs<N>(r, s);
    }
};
struct EllipsoidBuild {
    template <class N>
    Coeffs<N> operator()(const RayInput& r, const EllipsoidInput& s, const N&) const
    {
        return ellipsoid_coeffs<N>(r, s);
    }
};

} // namespace

QuadricAnswer solve_quadric(const RayInput& ray, const QuadricInput& s, Precision p)
{
    return entry(ray, s, p, true, QuadricBuild{});
}
QuadricAnswer solve_cylinder(const RayInput& ray, const CylinderInput& s, Precision p)
{
    return entry(ray, s, p, true, CylinderBuild{});
}
QuadricAnswer solve_cone(const RayInput& ray, const ConeInput& s, Precision p)
{
    return entry(ray, s, p, true, ConeBuild{});
}
QuadricAnswer solve_ellipsoid(const RayInput& ray, const EllipsoidInput& s, Precision p)
{
    return entry(ray, s, p, true, EllipsoidBuild{});
}

CurvedVerdict classify_quadric(const RayInput& ray, const QuadricInput& s, Precision p)
{
    return entry(ray, s, p, false, QuadricBuild{}).verdict;
}
CurvedVerdict classify_cylinder(const RayInput& ray, const CylinderInput& s, Precision p)
{
    return entry(ray, s, p, false, CylinderBuild{}).verdict;
}
CurvedVerdict classify_cone(const RayInput& ray, const ConeInput& s, Precision p)
{
    return entry(ray, s, p, false, ConeBuild{}).verdict;
}
CurvedVerdict classify_ellipsoid(const RayInput& ray, const EllipsoidInput& s, Precision p)
{
    return entry(ray, s, p, false, EllipsoidBuild{}).verdict;
}

} // namespace rayproof::oracle
