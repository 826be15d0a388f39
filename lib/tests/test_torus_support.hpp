// lib/tests/test_torus_support.hpp — helpers of the torus and polynomial tests: a long double
// reference (sampling + bisection on the factorised implicit function, independent of the
// library's quartic), case generators, ULP distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <rayproof/torus/intersect.hpp>

#include "test_support.hpp"

namespace rayproof_test {

using rayproof::Torus;
using LD = long double;

template <class T>
Torus<T> torus(const Vec3<T>& c, const Vec3<T>& axis, T R, T r)
{
    return Torus<T>{c, axis, R, r};
}

/// Calls f(method) for every torus method.
template <class F>
void for_each_torus_method(F&& f)
{
    namespace m = rayproof::torus_method;
    f(m::naive);
    f(m::yuksel);
    f(m::polished);
}

/// The torus' defining function along the ray in long double, written independently of the
/// library: F = G1·G2 with G_i = (dist_i - r)(dist_i + r), dist_i = hypot(ρ ∓ R, h).
struct ReferenceTorus {
    Vec3<LD> q0, d, n;
    LD R, r;

    template <class T>
    ReferenceTorus(const Ray<T>& ray, const Torus<T>& t)
        : q0(Vec3<LD>(ray.origin) - Vec3<LD>(t.center)), d(Vec3<LD>(ray.direction)),
          n(Vec3<LD>(t.axis) / std::sqrt(glm::dot(Vec3<LD>(t.axis), Vec3<LD>(t.axis)))), R(t.major), r(t.minor)
    {
    }
    Vec3<LD> point(LD t) const { return q0 + t * d; }
    LD at_point(const Vec3<LD>& q) const
    {
        const LD h = glm::dot(q, n);
        const Vec3<LD> qp = q - h * n;
        const LD rho = std::sqrt(glm::dot(qp, qp));
        const LD d1 = std::hypot(rho - R, h), d2 = std::hypot(rho + R, h);
        return (d1 - r) * (d1 + r) * ((d2 - r) * (d2 + r));
    }
    LD operator()(LD t) const { return at_point(point(t)); }
    /// Gradient direction of F at q (expanded formula, fine in long double for the tests' tori).
    Vec3<LD> gradient(const Vec3<LD>& q) const
    {
        const LD h = glm::dot(q, n);
        const Vec3<LD> qp = q - h * n;
        return LD(4) * (glm::dot(q, q) + R * R - r * r) * q - LD(8) * R * R * qp;
    }
};

/// All sign changes of F along the ray inside (t_min, t_max] ∩ the bounding ball's chord, each
/// bisected to long double resolution. Sampling with `samples` points on the chord: roots closer
/// than a sample spacing (grazing rays) may be missed, so generators aim transversally.
template <class T>
std::vector<LD> reference_roots(const Ray<T>& ray, const Torus<T>& t, int samples = 1 << 14)
{
    const ReferenceTorus f(ray, t);
    // Chord of the ball |q| <= (R + r)(1 + 2^-20).
    const LD a = glm::dot(f.d, f.d), b = glm::dot(f.q0, f.d);
    const LD rb = (f.R + f.r) * (1 + 0x1p-20L);
    const Vec3<LD> perp = f.q0 - (b / a) * f.d;
    const LD disc = rb * rb - glm::dot(perp, perp);
    std::vector<LD> out;
    if (!(disc > 0)) return out;
    const LD half = std::sqrt(disc / a), mid = -b / a;
    const LD t_max = std::min<LD>(ray.t_max, std::numeric_limits<T>::max());
    const LD lo = std::max<LD>(mid - half, ray.t_min), hi = std::min<LD>(mid + half, t_max);
    if (!(lo < hi)) return out;
    LD prev_t = lo, prev = f(lo);
    for (int i = 1; i <= samples; ++i) {
        const LD ti = i == samples ? hi : lo + (hi - lo) * LD(i) / LD(samples);
        const LD fi = f(ti);
        if ((prev < 0) != (fi < 0) || fi == 0) {
            LD x0 = prev_t, x1 = ti;
            const bool neg0 = prev < 0;
            for (int k = 0; k < 200; ++k) {
                const LD m = x0 + (x1 - x0) / 2;
                if (m == x0 || m == x1) break;
                const LD fm = f(m);
                if (fm == 0) {
                    x0 = x1 = m;
                    break;
                }
                ((fm < 0) == neg0 ? x0 : x1) = m;
            }
            const LD root = fi == 0 ? ti : x0 + (x1 - x0) / 2;
            if (root > ray.t_min && root <= t_max) out.push_back(root);
        }
        prev_t = ti;
        prev = fi;
    }
    return out;
}

/// |cos| of the angle between the ray and the surface normal at the root t (long double): small
/// for grazing crossings, whose roots are ill-conditioned (near-double).
template <class T>
double incidence_cos(const Ray<T>& ray, const Torus<T>& t, LD root)
{
    const ReferenceTorus f(ray, t);
    const Vec3<LD> g = f.gradient(f.point(root));
    return double(std::abs(glm::dot(g, f.d)) / std::sqrt(glm::dot(g, g) * glm::dot(f.d, f.d)));
}

/// |x - ref| in units of the spacing of T at ref (ULP of the exact value).
template <class T>
double ulp_error(T x, LD ref)
{
    if (ref == 0) return std::abs(LD(x)) / LD(std::numeric_limits<T>::denorm_min());
    const int e = std::ilogb(ref);
    const LD ulp = std::ldexp(LD(1), e - std::numeric_limits<T>::digits + 1);
    return double(std::abs(LD(x) - ref) / ulp);
}

/// A point on the torus surface at angles (phi around the axis, theta around the tube), in long
/// double; also its outward unit normal.
inline Vec3<LD> surface_point(const Vec3<LD>& c, const Vec3<LD>& n, LD R, LD r, LD phi, LD theta, Vec3<LD>* normal = nullptr)
{
    // Any orthonormal pair around n.
    const Vec3<LD> helper = std::abs(n.x) < 0.6L ? Vec3<LD>(1, 0, 0) : Vec3<LD>(0, 1, 0);
    Vec3<LD> b1 = glm::cross(n, helper);
    b1 /= std::sqrt(glm::dot(b1, b1));
    const Vec3<LD> b2 = glm::cross(n, b1);
    const Vec3<LD> radial = std::cos(phi) * b1 + std::sin(phi) * b2;
    const Vec3<LD> nn = std::cos(theta) * radial + std::sin(theta) * n;
    if (normal) *normal = nn;
    return c + R * radial + r * nn;
}

template <class T>
std::string describe(const Ray<T>& r, const Torus<T>& t)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, " t_min=%a t_max=%a centre=", double(r.t_min), double(r.t_max));
    std::string out = "origin=" + str(r.origin) + " dir=" + str(r.direction) + buf + str(t.center) + " axis=" + str(t.axis);
    std::snprintf(buf, sizeof buf, " R=%a r=%a", double(t.major), double(t.minor));
    return out + buf;
}

/// A ray from distance `dist` (in units of R) aimed at a random point of the torus surface that
/// faces it (cos of the incidence angle at least `min_cos`, so the crossing is transversal).
/// Everything is rounded to T; the reference is then computed for the rounded values.
template <class T>
std::pair<Ray<T>, Torus<T>> aimed_case(Rng& rng, double dist, double r_over_R, double min_cos = 0.3)
{
    const Vec3<double> c = rng.in_ball(10);
    const Vec3<double> axis = rng.unit_vector() * rng.uniform(0.5, 2);
    const double R = std::pow(2.0, rng.uniform(-2, 3));
    const double r = R * r_over_R;
    const Torus<T> t{Vec3<T>(c), Vec3<T>(axis), T(R), T(r)};
    const Vec3<LD> n = Vec3<LD>(t.axis) / std::sqrt(glm::dot(Vec3<LD>(t.axis), Vec3<LD>(t.axis)));
    for (;;) {
        Vec3<LD> nrm;
        const LD phi = LD(rng.uniform(0, 6.283185307179586)), theta = LD(rng.uniform(0, 6.283185307179586));
        const Vec3<LD> p = surface_point(Vec3<LD>(t.center), n, LD(t.major), LD(t.minor), phi, theta, &nrm);
        // The origin on the side the normal faces, at distance dist·R, direction into the surface.
        Vec3<LD> out_dir = nrm + LD(rng.uniform(-0.6, 0.6)) * Vec3<LD>(rng.unit_vector());
        out_dir /= std::sqrt(glm::dot(out_dir, out_dir));
        if (glm::dot(out_dir, nrm) < min_cos) continue;
        const Vec3<LD> e = p + LD(dist) * LD(t.major) * out_dir;
        const Vec3<LD> d = (p - e) * LD(std::pow(2.0, rng.uniform(-3, 3))) / LD(dist * R);
        Ray<T> ray{Vec3<T>(e), Vec3<T>(d), T(0), std::numeric_limits<T>::infinity()};
        return {ray, t};
    }
}

} // namespace rayproof_test
