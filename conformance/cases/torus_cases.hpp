// conformance/cases/torus_cases.hpp — the torus case families (issue 4): near-tangent rays, rays
// along and near the axis, far tiny tori, thin tori, origins on the surface, random.
//
// Deterministic for a seed (one random draw per statement: argument evaluation order is
// unspecified). Every case is built in double and rounded to T component by component, pinned
// (to_t: GCC 12.2's SLP bug would otherwise drop the double(float(x)) round trips); the oracle
// then answers for exactly the stored T values, so a case built "tangent" in double is near
// tangent after rounding, with either answer possible. For exact coincidences that survive the
// rounding, a quarter of the tangent, axis and surface cases use an axis-aligned torus (axis
// ±2^k·e_j) with dyadic centre and radii (m/8 times a common power of two, so R ± r, R + r
// offsets and the tangent points are exact in float): exactly tangent lines (double roots of the
// quartic), lines exactly on the axis, origins exactly on the surface. All other tori have an
// arbitrary axis direction and length. Surface points are parametrised by the ring angle θ and
// the tube angle φ (φ = 0: outer equator, φ = π: inner equator, φ = ±π/2: the top/bottom circles
// ρ = R, h = ±r) in the orthonormal frame (u, v, n) of the stored axis.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <rayproof/torus/torus.hpp>

#include "planar_cases.hpp"
#include "rng.hpp"

namespace rayproof::cases {

/// The torus families, in the order of their stream numbers (sub_seed(seed, 60 + family)).
enum class TorusFamily : std::uint8_t { tangent, axis, far, thin, surface, random };
inline constexpr int torus_family_count = 6;

/// How a torus case was built (per-kind diagnostics of the runner).
enum class TorusKind : std::uint8_t {
    outer_silhouette, // tangent: a line tangent to the outer half of the tube (cos φ > 0)
    hole_silhouette,  // tangent: tangent to the inner half along the tube circle (through the hole)
    top_circle,       // tangent: in the tangent plane h = ±r of the top/bottom circle
    on_axis,          // axis: on the axis (exactly, axis-aligned tori) or offset/tilted from it
    far_aimed,        // far / thin: aimed at a surface point facing the origin
    far_random,       // far / thin: aimed at a random point of the bounding ball (near the tube)
    on_surface,       // surface: origin on the surface (exactly, axis-aligned tori), t_min = 0 or < 0
    random,           // random: random torus, ray and window
    invalid,          // random: one invalid value (expected: miss)
};
inline constexpr int torus_kind_count = 9;

template <class T>
struct TorusCase {
    Ray<T> ray;
    Torus<T> shape;
    TorusKind kind = TorusKind::random;
    bool exact = false; ///< built axis-aligned and exact (the coincidence survives rounding)
};

namespace detail_torus {

inline constexpr double pi = 3.14159265358979323846;

/// x rounded to T and pinned.
template <class T>
T to_s(double x)
{
    T r = static_cast<T>(x);
    detail::pin(r);
    return r;
}

/// The frame of a stored torus, in double: centre, unit axis n, u ⊥ v ⊥ n, radii.
struct Frame {
    Vec3<double> c{0}, n{0, 0, 1}, u{1, 0, 0}, v{0, 1, 0};
    double R = 1, r = 0.25;
};

template <class T>
Frame frame_of(const Torus<T>& t)
{
    Frame f;
    f.c = Vec3<double>(t.center);
    f.n = glm::normalize(Vec3<double>(t.axis));
    // Any unit vector not parallel to n, then Gram–Schmidt (double; only a construction aid).
    const Vec3<double> seed = std::abs(f.n.x) < 0.6 ? Vec3<double>(1, 0, 0) : Vec3<double>(0, 1, 0);
    f.u = glm::normalize(seed - glm::dot(seed, f.n) * f.n);
    f.v = glm::cross(f.n, f.u);
    f.R = double(t.major);
    f.r = double(t.minor);
    return f;
}

/// Surface point, outward unit normal, and the unit tangents along the tube circle (e_tube) and
/// the ring (e_ring) at angles (θ, φ).
struct SurfacePoint {
    Vec3<double> p, normal, tube, ring;
};

inline SurfacePoint surface_point(const Frame& f, double theta, double phi)
{
    const Vec3<double> radial = std::cos(theta) * f.u + std::sin(theta) * f.v;
    SurfacePoint s;
    s.normal = std::cos(phi) * radial + std::sin(phi) * f.n;
    s.p = f.c + f.R * radial + f.r * s.normal;
    s.tube = -std::sin(phi) * radial + std::cos(phi) * f.n;
    s.ring = -std::sin(theta) * f.u + std::cos(theta) * f.v;
    return s;
}

/// A torus with an arbitrary axis (random direction, length 10^U(-2, 2)), centre in a cube of
/// half-width 4·scale, R = scale·U(1, 2), r = R·ratio; all rounded to T.
template <class T>
Torus<T> random_torus(Rng& rng, double scale, double ratio)
{
    Torus<T> t;
    const Vec3<double> c = scale * rng.in_box(-4, 4);
    const Vec3<double> dir = rng.unit_vector();
    const double len = rng.log_uniform(-2, 2);
    const double R = scale * rng.uniform(1, 2);
    t.center = to_t<T>(c);
    t.axis = to_t<T>(dir * len);
    t.major = to_s<T>(R);
    t.minor = to_s<T>(R * ratio);
    return t;
}

/// An axis-aligned torus: axis ±2^k·e_j, centre on the grid scale·m/8, R = scale·mR/8,
/// r = scale·mr/8 with mr < mR (ring torus; 8 significant bits at most: sums exact in float).
struct AlignedTorus {
    int j = 2;    // axis index
    double s = 1; // the common power of two
};

template <class T>
Torus<T> aligned_torus(Rng& rng, AlignedTorus& a, bool ring_only)
{
    Torus<T> t;
    a.j = int(rng.below(3));
    a.s = std::ldexp(1.0, int(rng.below(21)) - 10);
    const double mx = double(rng.below(65)) - 32;
    const double my = double(rng.below(65)) - 32;
    const double mz = double(rng.below(65)) - 32;
    t.center = to_t<T>(a.s * Vec3<double>(mx, my, mz) / 8.0);
    Vec3<double> ax(0);
    const double sign = rng.coin() ? 1.0 : -1.0;
    ax[a.j] = sign * std::ldexp(1.0, int(rng.below(9)) - 4);
    t.axis = to_t<T>(ax);
    const double mR = double(8 + rng.below(57));  // R in [1, 8]·s
    const double hi = ring_only ? mR - 1 : mR + 16; // r < R, or spindles too
    const double mr = double(1 + rng.below(std::uint64_t(hi)));
    t.major = to_s<T>(a.s * mR / 8);
    t.minor = to_s<T>(a.s * mr / 8);
    return t;
}

/// A ray from `origin` toward `target` (direction = (target - origin)·len), rounded to T.
template <class T>
Ray<T> toward(const Vec3<double>& origin, const Vec3<double>& target, double len)
{
    Ray<T> g;
    g.origin = to_t<T>(origin);
    g.direction = to_t<T>((target - origin) * len);
    return g;
}

/// A signed relative offset: 0 with probability 1/8, else ±10^U(lo, hi).
inline double signed_offset(Rng& rng, double lo, double hi)
{
    if (rng.below(8) == 0) return 0;
    const double m = rng.log_uniform(lo, hi);
    return rng.coin() ? m : -m;
}

/// A surface point facing `from` (outward normal toward it), up to 16 tries; false if none.
inline bool facing_point(Rng& rng, const Frame& f, const Vec3<double>& from, SurfacePoint& out)
{
    for (int k = 0; k < 16; ++k) {
        const double theta = rng.uniform(0, 2 * pi);
        const double phi = rng.uniform(0, 2 * pi);
        out = surface_point(f, theta, phi);
        if (glm::dot(out.normal, from - out.p) > 0) return true;
    }
    return false;
}

// ---- tangent -----------------------------------------------------------------------------------

template <class T>
TorusCase<T> tangent_case(Rng& rng)
{
    TorusCase<T> k;
    k.kind = static_cast<TorusKind>(rng.below(3)); // outer, hole, top
    const bool exact = rng.below(4) == 0;
    const double back_factor = rng.uniform(1.5, 8);
    const double len = rng.log_uniform(-1, 1);
    if (exact) {
        AlignedTorus a;
        k.shape = aligned_torus<T>(rng, a, true);
        k.exact = true;
        const Vec3<double> c(k.shape.center);
        const double R = double(k.shape.major), r = double(k.shape.minor);
        const int j = a.j, ia = (j + 1) % 3, ib = (j + 2) % 3;
        const double dir = rng.coin() ? 1.0 : -1.0;
        const double side = rng.coin() ? 1.0 : -1.0;
        const double D = a.s * double(8 * (8 + rng.below(57))) / 8; // dyadic, beyond the ball
        const double dl = std::ldexp(1.0, int(rng.below(9)) - 4);
        Vec3<double> o = c, d(0);
        if (k.kind == TorusKind::outer_silhouette) {
            // In the equatorial plane at distance R + r from the axis, along e_ia: touches the outer
            // equator at one point (double root).
            o[ib] = c[ib] + side * (R + r);
            o[ia] = c[ia] - dir * D;
            d[ia] = dir * dl;
        } else if (k.kind == TorusKind::hole_silhouette) {
            // Parallel to the axis at distance R - r: touches the inner equator from the hole.
            o[ia] = c[ia] + side * (R - r);
            o[j] = c[j] - dir * D;
            d[j] = dir * dl;
        } else {
            // In the plane h = ±r, a dyadic direction in the equatorial plane: touches the top
            // (bottom) circle ρ = R wherever it crosses it.
            o[j] = c[j] + side * r;
            const double x = a.s * (double(rng.below(33)) - 16) / 8; // crossing offset from the axis
            o[ib] = c[ib] + x;
            o[ia] = c[ia] - dir * D;
            d[ia] = dir * dl;
        }
        k.ray.origin = to_t<T>(o);
        k.ray.direction = to_t<T>(d);
        return k;
    }
    const double ratio = rng.log_uniform(-1.3, -0.05); // ring tori r/R in [0.05, 0.9]
    const double scale = std::ldexp(1.0, int(rng.below(21)) - 10);
    k.shape = random_torus<T>(rng, scale, ratio);
    const Frame f = frame_of(k.shape);
    const double theta = rng.uniform(0, 2 * pi);
    double phi = 0;
    if (k.kind == TorusKind::outer_silhouette) phi = rng.uniform(-0.5 * pi, 0.5 * pi);
    else if (k.kind == TorusKind::hole_silhouette) phi = rng.uniform(0.5 * pi, 1.5 * pi);
    else phi = rng.coin() ? 0.5 * pi : -0.5 * pi;
    const SurfacePoint s = surface_point(f, theta, phi);
    Vec3<double> w;
    if (k.kind == TorusKind::hole_silhouette) {
        w = s.tube; // the normal section is the tube circle: the line stays outside locally
    } else {
        const double a = rng.uniform(0, 2 * pi);
        w = std::cos(a) * s.tube + std::sin(a) * s.ring;
    }
    if (rng.coin()) w = -w;
    const double delta = signed_offset(rng, -15, -1); // + outside (near miss), - inside (two roots)
    const Vec3<double> touch = s.p + delta * f.r * s.normal;
    const double back = back_factor * (f.R + f.r);
    k.ray = toward<T>(touch - back * w, touch, len / back);
    return k;
}

// ---- axis ----------------------------------------------------------------------------------------

template <class T>
TorusCase<T> axis_case(Rng& rng)
{
    TorusCase<T> k;
    k.kind = TorusKind::on_axis;
    const double dir = rng.coin() ? 1.0 : -1.0;
    if (rng.below(4) == 0) {
        // Exactly on the axis of an axis-aligned torus: a ring torus is a miss, a spindle torus
        // (r > R) is touched at its singular points h = ±sqrt(r² - R²), a horn (r = R) at the centre.
        AlignedTorus a;
        k.shape = aligned_torus<T>(rng, a, false);
        k.exact = true;
        Vec3<double> o(k.shape.center), d(0);
        o[a.j] -= dir * a.s * double(8 * (16 + rng.below(49))) / 8;
        d[a.j] = dir * std::ldexp(1.0, int(rng.below(9)) - 4);
        k.ray.origin = to_t<T>(o);
        k.ray.direction = to_t<T>(d);
        return k;
    }
    const double ratio = rng.log_uniform(-1.3, 0.2); // includes spindles (r > R)
    const double scale = std::ldexp(1.0, int(rng.below(21)) - 10);
    k.shape = random_torus<T>(rng, scale, ratio);
    const Frame f = frame_of(k.shape);
    const double h0 = (f.R + f.r) * rng.uniform(1.5, 8);
    const double off = rng.below(4) == 0 ? 0.0 : rng.log_uniform(-9, -0.3); // fraction of R
    const double tilt = rng.below(4) == 0 ? 0.0 : rng.log_uniform(-9, -0.5);
    const double a1 = rng.uniform(0, 2 * pi);
    const double a2 = rng.uniform(0, 2 * pi);
    const Vec3<double> w1 = std::cos(a1) * f.u + std::sin(a1) * f.v;
    const Vec3<double> w2 = std::cos(a2) * f.u + std::sin(a2) * f.v;
    const Vec3<double> o = f.c - dir * h0 * f.n + off * f.R * w1;
    const Vec3<double> d = dir * f.n + tilt * w2;
    const double len = rng.log_uniform(-1, 1);
    k.ray.origin = to_t<T>(o);
    k.ray.direction = to_t<T>(d * (len / glm::length(d)));
    return k;
}

// ---- far / thin ----------------------------------------------------------------------------------

/// A ray from distance dist·R: aimed at a facing surface point (3/4) or at a point of the ball
/// |q| <= 1.1 (R + r) (1/4; for thin tori: within 3r of the core circle).
template <class T>
TorusCase<T> aimed_case(Rng& rng, double ratio, double dist_over_R, bool near_tube)
{
    TorusCase<T> k;
    const double scale = std::ldexp(1.0, int(rng.below(41)) - 20);
    k.shape = random_torus<T>(rng, scale, ratio);
    const Frame f = frame_of(k.shape);
    const Vec3<double> origin = f.c + dist_over_R * f.R * rng.unit_vector();
    const double len = rng.log_uniform(-1, 1) / (dist_over_R * f.R);
    SurfacePoint s;
    if (rng.below(4) != 0 && facing_point(rng, f, origin, s)) {
        k.kind = TorusKind::far_aimed;
        k.ray = toward<T>(origin, s.p, len);
        return k;
    }
    k.kind = TorusKind::far_random;
    Vec3<double> target;
    if (near_tube) {
        const double theta = rng.uniform(0, 2 * pi);
        const Vec3<double> core = f.c + f.R * (std::cos(theta) * f.u + std::sin(theta) * f.v);
        target = core + rng.in_ball(3 * f.r);
    } else {
        target = f.c + rng.in_ball(1.1 * (f.R + f.r));
    }
    k.ray = toward<T>(origin, target, len);
    return k;
}

// ---- surface ---------------------------------------------------------------------------------------

template <class T>
TorusCase<T> surface_case(Rng& rng)
{
    TorusCase<T> k;
    k.kind = TorusKind::on_surface;
    Vec3<double> o, outward;
    if (rng.below(4) == 0) {
        // Exactly on the surface: outer equator, inner equator, or top/bottom circle point.
        AlignedTorus a;
        k.shape = aligned_torus<T>(rng, a, true);
        k.exact = true;
        const Vec3<double> c(k.shape.center);
        const double R = double(k.shape.major), r = double(k.shape.minor);
        const int ia = (a.j + 1 + int(rng.below(2))) % 3;
        const double side = rng.coin() ? 1.0 : -1.0;
        const std::uint64_t where = rng.below(3);
        o = c;
        outward = Vec3<double>(0);
        if (where == 0) {
            o[ia] += side * (R + r);
            outward[ia] = side;
        } else if (where == 1) {
            o[ia] += side * (R - r);
            outward[ia] = -side;
        } else {
            const double up = rng.coin() ? 1.0 : -1.0;
            o[ia] += side * R;
            o[a.j] += up * r;
            outward[a.j] = up;
        }
    } else {
        const double ratio = rng.log_uniform(-2, 0.2);
        const double scale = std::ldexp(1.0, int(rng.below(41)) - 20);
        k.shape = random_torus<T>(rng, scale, ratio);
        const Frame f = frame_of(k.shape);
        const double theta = rng.uniform(0, 2 * pi);
        const double phi = rng.uniform(0, 2 * pi);
        const SurfacePoint s = surface_point(f, theta, phi);
        o = s.p;
        outward = s.normal;
    }
    // Direction: into the solid (1/3), out of it (1/3), or uniform (1/3).
    const std::uint64_t how = rng.below(3);
    Vec3<double> d = rng.unit_vector();
    if (how == 0 && glm::dot(d, outward) > 0) d = -d;
    else if (how == 1 && glm::dot(d, outward) < 0) d = -d;
    const double len = rng.log_uniform(-1, 1) * double(k.shape.major);
    k.ray.origin = to_t<T>(o);
    k.ray.direction = to_t<T>(d * len);
    // The window: t_min = 0 (the root at the origin excluded) or just below 0 (included).
    if (rng.below(8) == 0) k.ray.t_min = -std::numeric_limits<T>::denorm_min();
    return k;
}

// ---- random ------------------------------------------------------------------------------------------

template <class T>
TorusCase<T> random_case(Rng& rng)
{
    TorusCase<T> k;
    k.kind = TorusKind::random;
    const double ratio = rng.log_uniform(-1.5, 0.3);
    const double scale = std::ldexp(1.0, int(rng.below(41)) - 20);
    k.shape = random_torus<T>(rng, scale, ratio);
    const Frame f = frame_of(k.shape);
    const double dist = (f.R + f.r) * rng.log_uniform(0.05, 1.5);
    const Vec3<double> origin = f.c + dist * rng.unit_vector();
    const Vec3<double> target = f.c + rng.in_ball(1.1 * (f.R + f.r));
    k.ray = toward<T>(origin, target, rng.log_uniform(-1, 1) / dist);
    const std::uint64_t window = rng.below(16);
    constexpr T inf = std::numeric_limits<T>::infinity();
    if (window == 0) k.ray.t_min = -inf;
    else if (window == 1) k.ray.t_max = to_s<T>(rng.uniform(0, 1.5));
    else if (window == 2) k.ray.t_min = to_s<T>(rng.uniform(0, 1.2));
    if (rng.below(50) == 0) {
        // One invalid value (expected: miss).
        k.kind = TorusKind::invalid;
        constexpr T nan = std::numeric_limits<T>::quiet_NaN();
        const std::uint64_t how = rng.below(12);
        const int i = int(rng.below(3));
        switch (how) {
        case 0: k.ray.origin[i] = nan; break;
        case 1: k.ray.direction[i] = inf; break;
        case 2: k.ray.direction = Vec3<T>(0); break;
        case 3: k.ray.t_min = k.ray.t_max; break;
        case 4: k.shape.axis = Vec3<T>(0); break;
        case 5: k.shape.major = T(0); break;
        case 6: k.shape.minor = -T(0); break;
        case 7: k.shape.minor = -k.shape.minor; break;
        case 8: k.shape.major = inf; break;
        case 9: k.shape.minor = nan; break;
        case 10: k.shape.center[i] = -inf; break;
        default: k.ray.t_max = nan; break;
        }
    }
    return k;
}

} // namespace detail_torus

/// Cases per torus family at scale 1 (per precision).
inline constexpr std::size_t torus_cases_per_family = 100000;

/// n cases of one torus family (see the header comment); deterministic for (seed, family).
/// far: r/R in [0.1, 0.9], distance/R = 10^U(0.3, 6), scale 2^-20..2^20. thin: r/R = 10^U(-4, 0),
/// distance/(R + r) = 10^U(0.2, 1). tangent: offsets ±10^U(-15, -1)·r off the tangent point (or
/// none). axis: offset 10^U(-9, -0.3)·R and tilt 10^U(-9, -0.5) (or none), r/R up to 1.6.
template <class T>
std::vector<TorusCase<T>> torus_cases(TorusFamily family, std::size_t n, std::uint64_t seed)
{
    using namespace detail_torus;
    Rng rng(sub_seed(seed, 60 + static_cast<std::uint64_t>(family)));
    std::vector<TorusCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        switch (family) {
        case TorusFamily::tangent: out.push_back(tangent_case<T>(rng)); break;
        case TorusFamily::axis: out.push_back(axis_case<T>(rng)); break;
        case TorusFamily::far: {
            const double ratio = rng.uniform(0.1, 0.9);
            const double dist = rng.log_uniform(0.3, 6);
            out.push_back(aimed_case<T>(rng, ratio, dist, false));
            break;
        }
        case TorusFamily::thin: {
            const double ratio = rng.log_uniform(-4, 0);
            const double dist = (1 + ratio) * rng.log_uniform(0.2, 1);
            out.push_back(aimed_case<T>(rng, ratio, dist, true));
            break;
        }
        case TorusFamily::surface: out.push_back(surface_case<T>(rng)); break;
        case TorusFamily::random: out.push_back(random_case<T>(rng)); break;
        }
    }
    return out;
}

} // namespace rayproof::cases
