// conformance/oracle/planar_triangle.cpp — exact ray–triangle classification: signed volumes of
// the ray line against the three edges (the Plücker / scalar-triple-product form of the
// inside test, cf. Möller & Trumbore 1997 for the barycentric parametrisation), filtered by
// Interval_nt, exact in CGAL::Mpzf; exact rational t and barycentrics.
#include <algorithm>
#include <cmath>
#include <optional>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;
using detail::Ring;

namespace detail {

namespace {

template <class N>
void cross(const N u[3], const N v[3], N out[3])
{
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

Ring dot(const double d[3], const Ring v[3])
{
    return Ring(d[0]) * v[0] + Ring(d[1]) * v[1] + Ring(d[2]) * v[2];
}

I dot(const double d[3], const I v[3])
{
    return d[0] * v[0] + d[1] * v[1] + d[2] * v[2]; // double × interval: CGAL's faster scalar product
}

} // namespace

// ---- exact and interval quantities ----------------------------------------------------------

TriangleExact::TriangleExact(const double e[3], const double d[3], const double* a, const double* b, const double* c)
{
    Ring rel[3][3];
    const double* v[3] = {a, b, c};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) rel[i][k] = Ring(v[i][k]) - Ring(e[k]);
    Ring bc[3], ca[3], ab[3];
    cross(rel[1], rel[2], bc);
    cross(rel[2], rel[0], ca);
    cross(rel[0], rel[1], ab);
    w[0] = dot(d, bc);
    w[1] = dot(d, ca);
    w[2] = dot(d, ab);
    s = w[0] + w[1] + w[2];
    t_num = rel[0][0] * bc[0] + rel[0][1] * bc[1] + rel[0][2] * bc[2];
}

int TriangleExact::compare_t(double x) const
{
    return ring_sign(t_num - Ring(x) * s) * ring_sign(s);
}

int perturbed_crossing(const double e[3], const double d[3], const double* a, const double* b, const double* c)
{
    // Three generic, linearly independent directions (dyadic, so exact as doubles).
    static constexpr double w[3][3] = {{0x1.3c6ef372fe94fp-1, -0x1.9e3779b97f4a8p-2, 0x1.bb67ae8584caap-3},
                                       {-0x1.7d4e5f6a1b2c3p-3, 0x1.2f1e0d9c8b7a6p-1, 0x1.5a4b3c2d1e0f1p-2},
                                       {0x1.0e1d2c3b4a596p-2, 0x1.6f5e4d3c2b1a0p-3, -0x1.4c3b2a1908f7ep-1}};
    const TriangleExact x(e, d, a, b, c);
    const int s = ring_sign(x.s);
    if (s == 0) return 0; // edge-on or degenerate: no interior seen along d
    const double* v[3] = {a, b, c};
    int side[3];
    for (int i = 0; i < 3; ++i) {
        side[i] = ring_sign(x.w[i]);
        if (side[i] != 0) continue;
        // Edge i runs from v[i+1] to v[i+2] (w0 = d·((b-e)×(c-e))).
        const double* p = v[(i + 1) % 3];
        const double* q = v[(i + 2) % 3];
        Ring edge[3], dw[3];
        for (int k = 0; k < 3; ++k) edge[k] = Ring(q[k]) - Ring(p[k]);
        for (int k = 0; k < 3 && side[i] == 0; ++k) {
            // -det(d, w_k, edge) = -d·(w_k × edge)
            const Ring wk[3] = {Ring(w[k][0]), Ring(w[k][1]), Ring(w[k][2])};
            cross(wk, edge, dw);
            side[i] = -ring_sign(dot(d, dw));
        }
        if (side[i] == 0) return 0; // edge parallel to d: cannot happen with S != 0
    }
    return (side[0] == s && side[1] == s && side[2] == s) ? s : 0;
}

TriangleIntervals::TriangleIntervals(const double e[3], const double d[3], const double* a, const double* b,
                                     const double* c)
{
    const double* v[3] = {a, b, c};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) rel[i][k] = I(v[i][k]) - I(e[k]);
    I ca[3], ab[3];
    cross(rel[1], rel[2], bc);
    cross(rel[2], rel[0], ca);
    cross(rel[0], rel[1], ab);
    w[0] = dot(d, bc);
    w[1] = dot(d, ca);
    w[2] = dot(d, ab);
    s = w[0] + w[1] + w[2];
}

// ---- the filtered test ----------------------------------------------------------------------

TriangleTest test_triangle(const double e[3], const double d[3], const double* a, const double* b, const double* c,
                           double t0, double t1, std::optional<TriangleExact>& exact)
{
    TriangleTest out;
    const TriangleIntervals q(e, d, a, b, c);
    auto get_exact = [&]() -> const TriangleExact& {
        if (!exact) exact.emplace(e, d, a, b, c);
        return *exact;
    };
    // Inside the closed triangle (for the line): no two w of strictly opposite signs, not all 0.
    out.s_sign = certain_sign(q.s);
    bool pos = false, neg = false, undecided = false;
    for (const I& w : q.w) {
        const int s = certain_sign(w);
        pos |= s == 1;
        neg |= s == -1;
        undecided |= s == uncertain;
    }
    if (pos && neg) return out;
    if (undecided) {
        const NearestScope nearest;
        const TriangleExact& x = get_exact();
        pos = neg = false;
        for (const Ring& w : x.w) {
            const int s = ring_sign(w);
            pos |= s > 0;
            neg |= s < 0;
        }
        out.s_sign = ring_sign(x.s);
        if (pos && neg) return out;
    }
    if (!pos && !neg) { // all w exactly 0: S == 0, the line lies in the plane (or N == 0)
        out.kind = TriangleTest::parallel;
        out.coplanar = true;
        out.s_sign = 0;
        return out;
    }
    out.sigma = pos ? 1 : -1; // S = w0 + w1 + w2 has the common sign
    out.s_sign = out.sigma;
    // t = T/S in (t0, t1]: enclosure first, exact sign of (T - x·S)·sign(S) when undecided.
    I t_enc;
    if (certain_sign(q.s) == out.sigma) {
        t_enc = q.t_num() / q.s;
    } else {
        I tn, sn;
        {
            const NearestScope nearest;
            tn = ring_interval(get_exact().t_num);
            sn = ring_interval(get_exact().s);
        }
        t_enc = tn / sn;
    }
    int lo = above(t_enc, t0);
    if (lo == 0) {
        const NearestScope nearest;
        lo = get_exact().compare_t(t0) > 0 ? 1 : -1;
    }
    if (lo < 0) return out;
    int hi = above(t_enc, t1);
    if (hi == 0) {
        const NearestScope nearest;
        hi = get_exact().compare_t(t1) > 0 ? 1 : -1;
    }
    if (hi > 0) return out;
    out.kind = TriangleTest::hit;
    // t0 < t <= t1 is proven: intersect (std::max / std::min also discard NaN bounds here).
    out.t_lo = std::max(t0, t_enc.inf());
    out.t_hi = std::min(t1, t_enc.sup());
    return out;
}

// ---- coplanar contact and degeneracy --------------------------------------------------------

bool coplanar_segment_meets(const double e[3], const double d[3], const double* a, const double* b, const double* c,
                            double t0, double t1)
{
    // Project along an axis with N_k != 0 (any such axis preserves incidence in the plane).
    Ring ba[3], ca[3], n[3];
    for (int k = 0; k < 3; ++k) {
        ba[k] = Ring(b[k]) - Ring(a[k]);
        ca[k] = Ring(c[k]) - Ring(a[k]);
    }
    cross(ba, ca, n);
    int k = 0;
    while (k < 3 && ring_sign(n[k]) == 0) ++k;
    if (k == 3) return false; // degenerate
    const int ix = k == 0 ? 1 : 0, iy = k == 2 ? 1 : 2;
    const double* v[3] = {a, b, c};
    auto cross2 = [](const Ring& ux, const Ring& uy, const Ring& vx, const Ring& vy) { return ux * vy - uy * vx; };
    const int sigma = ring_sign(cross2(ba[ix], ba[iy], ca[ix], ca[iy])); // = ±sign(N_k) != 0
    // Inside iff sigma·(alpha_i + beta_i·t) >= 0 for the three edges (p, q):
    // alpha = cross2(q - p, e - p), beta = cross2(q - p, d).
    bool have_lo = false, have_hi = false;
    Gmpq lo, hi;
    for (int i = 0; i < 3; ++i) {
        const double* p = v[i];
        const double* r = v[(i + 1) % 3];
        const Ring ex = Ring(r[ix]) - Ring(p[ix]), ey = Ring(r[iy]) - Ring(p[iy]);
        const Ring alpha = cross2(ex, ey, Ring(e[ix]) - Ring(p[ix]), Ring(e[iy]) - Ring(p[iy]));
        const Ring beta = cross2(ex, ey, Ring(d[ix]), Ring(d[iy]));
        const int sb = sigma * ring_sign(beta);
        if (sb == 0) {
            if (sigma * ring_sign(alpha) < 0) return false; // the line is outside this edge
            continue;
        }
        const Gmpq root = -to_gmpq(alpha) / to_gmpq(beta);
        if (sb > 0) { // t >= root
            if (!have_lo || root > lo) lo = root;
            have_lo = true;
        } else { // t <= root
            if (!have_hi || root < hi) hi = root;
            have_hi = true;
        }
    }
    // [lo, hi] meets (t0, t1] iff lo <= hi, hi > t0 and lo <= t1.
    if (have_lo && have_hi && lo > hi) return false;
    if (have_hi && !(hi > Gmpq(t0))) return false;
    if (have_lo && !(lo <= Gmpq(t1))) return false;
    return true;
}

bool triangle_degenerate(const double* a, const double* b, const double* c)
{
    {
        const UpwardScope up;
        I ba[3], ca[3], n[3];
        for (int k = 0; k < 3; ++k) {
            ba[k] = I(b[k]) - I(a[k]);
            ca[k] = I(c[k]) - I(a[k]);
        }
        cross(ba, ca, n);
        for (const I& x : n) {
            const int s = certain_sign(x);
            if (s == 1 || s == -1) return false;
        }
    }
    const NearestScope nearest;
    Ring ba[3], ca[3], n[3];
    for (int k = 0; k < 3; ++k) {
        ba[k] = Ring(b[k]) - Ring(a[k]);
        ca[k] = Ring(c[k]) - Ring(a[k]);
    }
    cross(ba, ca, n);
    return ring_sign(n[0]) == 0 && ring_sign(n[1]) == 0 && ring_sign(n[2]) == 0;
}

} // namespace detail

// ---- API ------------------------------------------------------------------------------------

namespace {

struct TriangleCase {
    detail::RayState state = detail::RayState::invalid;
    double t0 = 0, t1 = 0;
};

TriangleCase prepare_triangle(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                              Precision precision)
{
    detail::check_ray_precision(ray, precision);
    for (const Point3* p : {&v0, &v1, &v2}) detail::check_precision(p->data(), 3, precision);
    TriangleCase c;
    c.state = detail::clamp_ray(ray, precision, c.t0, c.t1);
    for (const Point3* p : {&v0, &v1, &v2})
        for (double x : *p)
            if (!std::isfinite(x)) c.state = detail::RayState::invalid;
    return c;
}

detail::TriangleTest run_test(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                              const TriangleCase& c, std::optional<detail::TriangleExact>& exact)
{
    const detail::UpwardScope up;
    return detail::test_triangle(ray.origin, ray.direction, v0.data(), v1.data(), v2.data(), c.t0, c.t1, exact);
}

} // namespace

PlanarVerdict classify_triangle(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                                Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    const TriangleCase c = prepare_triangle(ray, v0, v1, v2, precision);
    if (c.state == detail::RayState::invalid) return PlanarVerdict::invalid;
    if (c.state == detail::RayState::empty) return PlanarVerdict::miss;
    std::optional<detail::TriangleExact> exact;
    return run_test(ray, v0, v1, v2, c, exact).kind == detail::TriangleTest::hit ? PlanarVerdict::hit
                                                                                   : PlanarVerdict::miss;
}

TriangleAnswer solve_triangle(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                              Precision precision)
{
    const detail::NearestScope clean;
    const TriangleCase c = prepare_triangle(ray, v0, v1, v2, precision);
    TriangleAnswer out;
    if (c.state == detail::RayState::invalid) return out;
    out.verdict = PlanarVerdict::miss;
    std::optional<detail::TriangleExact> exact;
    int s_sign = detail::uncertain;
    if (c.state == detail::RayState::ok) {
        const detail::TriangleTest r = run_test(ray, v0, v1, v2, c, exact);
        s_sign = r.s_sign;
        if (r.kind == detail::TriangleTest::hit) {
            if (!exact) exact.emplace(ray.origin, ray.direction, v0.data(), v1.data(), v2.data());
            const Gmpq s = detail::to_gmpq(exact->s);
            out.verdict = PlanarVerdict::hit;
            out.t = ExactRoot(detail::to_gmpq(exact->t_num) / s);
            out.u = ExactRoot(detail::to_gmpq(exact->w[1]) / s);
            out.v = ExactRoot(detail::to_gmpq(exact->w[2]) / s);
            out.front_face = r.sigma < 0;
            return out;
        }
    }
    // Misses: classify edge-on (S == 0, N != 0) and degenerate (N == 0) exactly.
    if (s_sign == detail::uncertain) {
        if (!exact) exact.emplace(ray.origin, ray.direction, v0.data(), v1.data(), v2.data());
        s_sign = detail::ring_sign(exact->s);
    }
    if (s_sign == 0) {
        out.degenerate = detail::triangle_degenerate(v0.data(), v1.data(), v2.data());
        out.edge_on = !out.degenerate;
    }
    return out;
}

bool triangle_meets_exact(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                          Precision precision)
{
    const detail::NearestScope clean;
    const TriangleCase c = prepare_triangle(ray, v0, v1, v2, precision);
    if (c.state != detail::RayState::ok) return false;
    if (detail::triangle_degenerate(v0.data(), v1.data(), v2.data())) return false;
    std::optional<detail::TriangleExact> exact;
    const detail::TriangleTest r = run_test(ray, v0, v1, v2, c, exact);
    if (r.kind == detail::TriangleTest::hit) return true;
    if (r.kind == detail::TriangleTest::parallel && r.coplanar)
        return detail::coplanar_segment_meets(ray.origin, ray.direction, v0.data(), v1.data(), v2.data(), c.t0, c.t1);
    return false;
}

} // namespace rayproof::oracle
