// conformance/cases/csg_cases.hpp — the "csg" case family: random CSG trees of spheres and boxes
// with exact coincidences, and rays aimed at their decision boundaries; and its curved-leaf part
// (csg_curved_cases: quadrics, infinite cylinders, ellipsoids, plane half-spaces).
//
// Deterministic for a seed (one random draw per statement: argument evaluation order is
// unspecified). Every primitive value is a small dyadic m/8 times a power-of-two scale, exact in
// float and double, so coincidences are exact: boxes sharing a face or an edge, equal spheres and
// boxes (distinct primitives), spheres tangent to a box face or to another sphere, concentric
// spheres. Rays: random; aimed exactly (exact_aim: origin + 1·direction == target) at box corners,
// edge midpoints and face points, and at sphere poles (the contact points of the tangencies);
// grazing a sphere (distance r·(1 ± δ), δ down to 1e-12); exactly
// tangent to a sphere (axis-aligned, D = 0); origins exactly on a box face or a sphere pole with
// t_min = 0; axis-parallel with ±0 components and the origin on face planes. About 2% of the
// primitives are degenerate (radius 0 or -0, NaN centre, lo > hi, an infinite bound: no span) and
// about 1% of the trees invalid (a cycle, an out-of-range leaf or root, an invalid operation).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <rayproof/csg/tree.hpp>

#include "planar_cases.hpp"
#include "rng.hpp"

namespace rayproof::cases {

/// How a csg case's ray was built.
enum class CsgRayKind : std::uint8_t { random, corner, edge, face, graze, tangent, on_surface, axis, pole };

/// Number of CsgRayKind values.
inline constexpr int csg_ray_kind_count = 9;

template <class T>
struct CsgCase {
    Ray<T> ray;
    CsgTree<T> shape;
    CsgRayKind kind = CsgRayKind::random;
};

namespace detail_csg {

/// A primitive in double (exact in T by construction).
struct Prim {
    bool sphere = true;
    Vec3<double> c{0};
    double r = 0;
    Vec3<double> lo{0}, hi{0};
    bool degenerate = false;
};

/// m/8 for an integer m in [lo, hi].
inline double grid(Rng& rng, int lo, int hi)
{
    const auto m = static_cast<std::int64_t>(rng.below(std::uint64_t(hi - lo + 1))) + lo;
    return double(m) / 8;
}

inline Vec3<double> grid_point(Rng& rng, int lo, int hi)
{
    const double x = grid(rng, lo, hi);
    const double y = grid(rng, lo, hi);
    const double z = grid(rng, lo, hi);
    return {x, y, z};
}

inline Prim fresh_sphere(Rng& rng, double s)
{
    Prim p;
    p.sphere = true;
    p.c = s * grid_point(rng, -8, 8);
    p.r = s * grid(rng, 3, 12);
    return p;
}

inline Prim fresh_box(Rng& rng, double s)
{
    Prim p;
    p.sphere = false;
    p.lo = s * grid_point(rng, -16, 4);
    for (int a = 0; a < 3; ++a) p.hi[a] = p.lo[a] + s * grid(rng, 2, 20);
    return p;
}

/// A new primitive related to `q` by an exact coincidence (or a fresh one).
inline Prim related(Rng& rng, const Prim& q, double s)
{
    const std::uint64_t how = rng.below(5);
    if (how == 0) return q; // an equal copy (a distinct primitive)
    if (!q.sphere && how <= 2) {
        // A box sharing a face (how 1) or an edge (how 2) with q: touching from outside or
        // flush inside, the other axes overlapping or equal.
        Prim p = fresh_box(rng, s);
        const int axes = how == 1 ? 1 : 2;
        const int first = int(rng.below(3));
        for (int k = 0; k < 3; ++k) {
            const int a = (first + k) % 3;
            const double ext = s * grid(rng, 1, 16);
            if (k < axes) {
                const std::uint64_t side = rng.below(4);
                if (side == 0) { p.lo[a] = q.hi[a]; p.hi[a] = q.hi[a] + ext; }      // outside, above
                else if (side == 1) { p.hi[a] = q.lo[a]; p.lo[a] = q.lo[a] - ext; } // outside, below
                else if (side == 2) { p.hi[a] = q.hi[a]; p.lo[a] = q.hi[a] - ext; } // flush, shared face
                else { p.lo[a] = q.lo[a]; p.hi[a] = q.lo[a] + ext; }
            } else if (rng.coin()) {
                p.lo[a] = q.lo[a];
                p.hi[a] = q.hi[a];
            }
        }
        return p;
    }
    if (!q.sphere) {
        // A sphere tangent to a face of q (from outside or inside), touching point on the face.
        Prim p;
        p.sphere = true;
        p.r = s * grid(rng, 2, 12);
        const int a = int(rng.below(3));
        const std::uint64_t side = rng.below(4);
        for (int b = 0; b < 3; ++b) {
            const double w = grid(rng, 0, 8); // eighths of the face
            p.c[b] = q.lo[b] + (q.hi[b] - q.lo[b]) * w;
        }
        if (side == 0) p.c[a] = q.hi[a] + p.r;
        else if (side == 1) p.c[a] = q.lo[a] - p.r;
        else if (side == 2) p.c[a] = q.hi[a] - p.r;
        else p.c[a] = q.lo[a] + p.r;
        return p;
    }
    // q is a sphere: tangent externally along an axis, concentric, or a box tangent to it.
    Prim p;
    if (how == 1 || how == 2) {
        p.sphere = true;
        p.r = s * grid(rng, 2, 12);
        p.c = q.c;
        if (how == 1) {
            const int a = int(rng.below(3));
            const double sign = rng.coin() ? 1.0 : -1.0;
            p.c[a] = q.c[a] + sign * (q.r + p.r);
        }
        return p;
    }
    p = fresh_box(rng, s);
    const int a = int(rng.below(3));
    const double ext = p.hi[a] - p.lo[a];
    if (rng.coin()) {
        p.lo[a] = q.c[a] + q.r;
        p.hi[a] = p.lo[a] + ext;
    } else {
        p.hi[a] = q.c[a] - q.r;
        p.lo[a] = p.hi[a] - ext;
    }
    return p;
}

inline Prim degenerate(Rng& rng, double s)
{
    Prim p = rng.coin() ? fresh_sphere(rng, s) : fresh_box(rng, s);
    p.degenerate = true;
    const std::uint64_t how = rng.below(4);
    if (p.sphere) {
        if (how == 0) p.r = 0;
        else if (how == 1) p.r = -0.0;
        else if (how == 2) p.c.x = std::numeric_limits<double>::quiet_NaN();
        else p.r = -p.r;
    } else {
        const int a = int(rng.below(3));
        if (how == 0) std::swap(p.lo[a], p.hi[a]); // lo > hi: empty
        else if (how == 1) p.hi[a] = std::numeric_limits<double>::infinity();
        else if (how == 2) p.lo[a] = -std::numeric_limits<double>::infinity();
        else p.lo[a] = std::numeric_limits<double>::quiet_NaN();
    }
    return p;
}

/// A dyadic point on a face of box q (eighths of the face).
inline Vec3<double> face_point(Rng& rng, const Prim& q)
{
    Vec3<double> t;
    for (int b = 0; b < 3; ++b) {
        const double w = grid(rng, 0, 8);
        t[b] = q.lo[b] + (q.hi[b] - q.lo[b]) * w;
    }
    const int a = int(rng.below(3));
    t[a] = rng.coin() ? q.lo[a] : q.hi[a];
    return t;
}

template <class T>
void signed_zeros(Rng& rng, Vec3<T>& d)
{
    for (int a = 0; a < 3; ++a)
        if (d[a] == T(0) && rng.coin()) d[a] = -T(0);
}

} // namespace detail_csg

/// n cases of the csg family (1..8 leaves per tree, scale 2^-20..2^20).
template <class T>
std::vector<CsgCase<T>> csg_cases(std::size_t n, std::uint64_t seed)
{
    using namespace detail_csg;
    Rng rng(sub_seed(seed, 41));
    std::vector<CsgCase<T>> out;
    out.reserve(n);
    constexpr T inf = std::numeric_limits<T>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        CsgCase<T> k;
        const double s = std::ldexp(1.0, int(rng.below(41)) - 20);
        // ---- primitives -------------------------------------------------------------------------
        const int leaves = 1 + int(rng.below(8));
        std::vector<Prim> prims;
        for (int j = 0; j < leaves; ++j) {
            const std::uint64_t what = rng.below(100);
            Prim p;
            if (what < 2) p = degenerate(rng, s);
            else if (what < 50 && !prims.empty()) {
                const std::size_t from = rng.below(prims.size());
                p = prims[from].degenerate ? fresh_box(rng, s) : related(rng, prims[from], s);
            } else p = rng.coin() ? fresh_sphere(rng, s) : fresh_box(rng, s);
            prims.push_back(p);
        }
        std::vector<std::uint32_t> pool;
        for (const Prim& p : prims) {
            if (p.sphere) pool.push_back(k.shape.add_leaf(Sphere<T>{to_t<T>(p.c), static_cast<T>(p.r)}));
            else pool.push_back(k.shape.add_leaf(Box<T>{to_t<T>(p.lo), to_t<T>(p.hi)}));
        }
        // ---- tree: random pairs combined until one root is left --------------------------------
        while (pool.size() > 1) {
            const std::size_t ia = rng.below(pool.size());
            const std::uint32_t a = pool[ia];
            pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(ia));
            const std::size_t ib = rng.below(pool.size());
            const std::uint64_t which = rng.below(4); // union half of the time: fewer empty solids
            const CsgOp op = which < 2 ? CsgOp::union_ : which == 2 ? CsgOp::intersection : CsgOp::difference;
            pool[ib] = k.shape.add_operation(op, a, pool[ib]);
        }
        if (rng.below(100) == 0) { // an invalid tree
            const std::uint64_t how = rng.below(4);
            CsgTree<T>& t = k.shape;
            if (how == 0) t.root = static_cast<std::uint32_t>(t.nodes.size());
            else if (how == 1) t.nodes[0].a = static_cast<std::uint32_t>(t.primitives.size());
            else if (how == 2) t.add_operation(CsgOp::union_, t.root, static_cast<std::uint32_t>(t.nodes.size()));
            else t.add_operation(static_cast<CsgOp>(3 + rng.below(250)), t.root, t.root);
        }
        // Boxes and spheres to aim at (non-degenerate).
        std::vector<const Prim*> boxes, spheres;
        for (const Prim& p : prims)
            if (!p.degenerate) (p.sphere ? spheres : boxes).push_back(&p);
        // ---- ray ---------------------------------------------------------------------------------
        auto kind = static_cast<CsgRayKind>(rng.below(csg_ray_kind_count));
        if ((kind == CsgRayKind::corner || kind == CsgRayKind::edge || kind == CsgRayKind::face) && boxes.empty())
            kind = CsgRayKind::random;
        if ((kind == CsgRayKind::graze || kind == CsgRayKind::tangent || kind == CsgRayKind::pole) && spheres.empty())
            kind = CsgRayKind::random;
        k.kind = kind;
        std::optional<Ray<T>> r;
        if (kind == CsgRayKind::corner || kind == CsgRayKind::edge || kind == CsgRayKind::face) {
            const Prim& q = *boxes[rng.below(boxes.size())];
            Vec3<double> target;
            if (kind == CsgRayKind::corner) {
                for (int a = 0; a < 3; ++a) target[a] = rng.coin() ? q.lo[a] : q.hi[a];
            } else if (kind == CsgRayKind::edge) {
                const int free_axis = int(rng.below(3));
                for (int a = 0; a < 3; ++a) {
                    if (a == free_axis) target[a] = 0.5 * (q.lo[a] + q.hi[a]);
                    else target[a] = rng.coin() ? q.lo[a] : q.hi[a];
                }
            } else {
                target = face_point(rng, q);
            }
            r = exact_aim<T>(rng, target, s * 8);
            if (r) {
                const std::uint64_t tm = rng.below(8); // the target is at t = 1 exactly
                if (tm == 0) r->t_max = T(1);
                else if (tm == 1) r->t_max = rayproof::detail::next_down(T(1));
            }
        } else if (kind == CsgRayKind::pole) {
            // Exactly at a pole c ± r·e_a: the contact point of a sphere tangent to a box face or
            // to another sphere along an axis (there the exact roots coincide with the box's
            // rational face parameter or the other sphere's root).
            const Prim& q = *spheres[rng.below(spheres.size())];
            const int a = int(rng.below(3));
            Vec3<double> target = q.c;
            target[a] = rng.coin() ? q.c[a] + q.r : q.c[a] - q.r;
            r = exact_aim<T>(rng, target, s * 8);
        } else if (kind == CsgRayKind::graze) {
            const Prim& q = *spheres[rng.below(spheres.size())];
            const Vec3<double> u = rng.unit_vector();
            Vec3<double> w = glm::cross(u, rng.unit_vector());
            const double wl = glm::length(w);
            if (wl > 1e-3) {
                w /= wl;
                const double delta = rng.coin() ? rng.log_uniform(-12, -3) : -rng.log_uniform(-12, -3);
                const Vec3<double> p = q.c + q.r * (1 + delta) * u;
                const double back = s * rng.uniform(4, 16);
                Ray<T> g;
                g.origin = to_t<T>(p - back * w);
                g.direction = to_t<T>(w * rng.log_uniform(-1, 1));
                r = g;
            }
        } else if (kind == CsgRayKind::tangent) {
            // Along axis a at distance exactly r from the centre in axis b: D = 0 exactly.
            const Prim& q = *spheres[rng.below(spheres.size())];
            const int a = int(rng.below(3));
            const int b = (a + 1 + int(rng.below(2))) % 3;
            Ray<T> g;
            Vec3<double> o = q.c;
            o[b] = rng.coin() ? q.c[b] + q.r : q.c[b] - q.r;
            const double dir = rng.coin() ? 1.0 : -1.0;
            o[a] = q.c[a] - dir * s * grid(rng, 24, 64);
            Vec3<double> d(0);
            d[a] = dir * std::ldexp(1.0, int(rng.below(9)) - 4);
            g.origin = to_t<T>(o);
            g.direction = to_t<T>(d);
            signed_zeros(rng, g.direction);
            r = g;
        } else if (kind == CsgRayKind::on_surface) {
            // The origin exactly on a box face or a sphere pole, t_min = 0.
            Vec3<double> o;
            if (!boxes.empty() && (spheres.empty() || rng.coin())) {
                const Prim& q = *boxes[rng.below(boxes.size())];
                o = face_point(rng, q);
            } else if (!spheres.empty()) {
                const Prim& q = *spheres[rng.below(spheres.size())];
                o = q.c;
                const int a = int(rng.below(3));
                o[a] = rng.coin() ? q.c[a] + q.r : q.c[a] - q.r;
            } else {
                o = s * grid_point(rng, -16, 16);
            }
            Ray<T> g;
            g.origin = to_t<T>(o);
            if (rng.coin()) {
                g.direction = to_t<T>(rng.unit_vector());
            } else {
                Vec3<double> d(0);
                const int a = int(rng.below(3));
                d[a] = rng.coin() ? 1.0 : -1.0;
                g.direction = to_t<T>(d);
                signed_zeros(rng, g.direction);
            }
            r = g;
        } else if (kind == CsgRayKind::axis) {
            // Axis-parallel, the other coordinates on face planes of a box or tangent planes of a
            // sphere, or on the grid; ±0 components.
            const int a = int(rng.below(3));
            const double dir = rng.coin() ? 1.0 : -1.0;
            Vec3<double> o = s * grid_point(rng, -16, 16);
            for (int b = 0; b < 3; ++b) {
                if (b == a) continue;
                const std::uint64_t src = rng.below(3);
                if (src == 0 && !boxes.empty()) {
                    const Prim& q = *boxes[rng.below(boxes.size())];
                    o[b] = rng.coin() ? q.lo[b] : q.hi[b];
                } else if (src == 1 && !spheres.empty()) {
                    const Prim& q = *spheres[rng.below(spheres.size())];
                    o[b] = rng.coin() ? q.c[b] + q.r : q.c[b];
                }
            }
            o[a] = -dir * s * 8;
            Vec3<double> d(0);
            d[a] = dir;
            Ray<T> g;
            g.origin = to_t<T>(o);
            g.direction = to_t<T>(d);
            signed_zeros(rng, g.direction);
            r = g;
        }
        if (!r) { // random (and the fallback of failed aims)
            k.kind = CsgRayKind::random;
            // Toward a random point near a random primitive's centre.
            const Vec3<double> o = s * 6.0 * rng.unit_vector();
            const Prim& q = prims[rng.below(prims.size())];
            const Vec3<double> centre = q.sphere ? q.c : 0.5 * (q.lo + q.hi);
            const Vec3<double> jitter = s * rng.in_box(-0.75, 0.75);
            const Vec3<double> target = std::isfinite(glm::dot(centre, centre)) ? centre + jitter : jitter;
            Ray<T> g;
            g.origin = to_t<T>(o);
            g.direction = to_t<T>(target - o);
            if (rng.below(16) == 0) g.t_min = -inf; // spans behind the origin count too
            r = g;
        }
        k.ray = *r;
        out.push_back(k);
    }
    return out;
}

/// n cases of the curved-leaf part of the csg family (issue 4): trees of 2..6 leaves mixing
/// spheres, boxes, ellipsoids, infinite cylinders (axis-aligned or diagonal), general quadrics —
/// plane half-spaces on box faces (exactly coincident faces), spheres written as quadrics equal to
/// a sphere or ellipsoid leaf (exactly coincident surfaces), one- and two-sheet hyperboloids and
/// double cones (unbounded: spans to ±inf) — and about 3% finite (open) cylinders, which are not
/// solids and contribute no span. Every value is a small dyadic times a power-of-two scale (exact
/// in float). Rays: random toward a leaf (random kind), axis-parallel on the grid (axis kind:
/// A = 0 for the cylinders and the planes), or from a point of a plane half-space's face
/// (on_surface kind). Tori are not generated: the CSG oracle has no exact torus leaf
/// (csg_oracle.hpp). Deterministic for a seed (a separate stream from csg_cases).
template <class T>
std::vector<CsgCase<T>> csg_curved_cases(std::size_t n, std::uint64_t seed)
{
    using namespace detail_csg;
    Rng rng(sub_seed(seed, 43));
    std::vector<CsgCase<T>> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        CsgCase<T> k;
        const double s = std::ldexp(1.0, int(rng.below(21)) - 10);
        const int leaves = 2 + int(rng.below(5));
        std::vector<std::uint32_t> pool;
        std::vector<Vec3<double>> centres; // where the random rays aim
        std::vector<Prim> solids;          // spheres and boxes, for exact coincidences
        Vec3<double> face_origin(0);
        bool have_face = false;
        for (int j = 0; j < leaves; ++j) {
            const std::uint64_t what = rng.below(100);
            if (what < 20) { // sphere or box
                const Prim p = rng.coin() ? fresh_sphere(rng, s) : fresh_box(rng, s);
                solids.push_back(p);
                if (p.sphere) pool.push_back(k.shape.add_leaf(Sphere<T>{to_t<T>(p.c), static_cast<T>(p.r)}));
                else pool.push_back(k.shape.add_leaf(Box<T>{to_t<T>(p.lo), to_t<T>(p.hi)}));
                centres.push_back(p.sphere ? p.c : 0.5 * (p.lo + p.hi));
            } else if (what < 38) { // ellipsoid (a third of them a sphere: radii equal)
                const Vec3<double> c = s * grid_point(rng, -8, 8);
                Vec3<double> r;
                const bool round = rng.below(3) == 0;
                const double r0 = s * grid(rng, 3, 12);
                for (int a = 0; a < 3; ++a) r[a] = round ? r0 : s * grid(rng, 3, 12);
                pool.push_back(k.shape.add_leaf(Ellipsoid<T>{to_t<T>(c), to_t<T>(r)}));
                centres.push_back(c);
                if (round) {
                    Prim p;
                    p.sphere = true;
                    p.c = c;
                    p.r = r0;
                    solids.push_back(p);
                }
            } else if (what < 56) { // cylinder: infinite, 3% of all leaves finite
                const Vec3<double> b = s * grid_point(rng, -8, 8);
                Vec3<double> ax(0);
                const std::uint64_t how = rng.below(4);
                if (how < 3) ax[int(how)] = s * grid(rng, 4, 16) * (rng.coin() ? 1 : -1);
                else ax = s * Vec3<double>(1, 1, rng.coin() ? 0 : 1);
                const double r = s * grid(rng, 2, 10);
                const bool finite = rng.below(6) == 0;
                pool.push_back(k.shape.add_leaf(Cylinder<T>{to_t<T>(b), to_t<T>(ax), static_cast<T>(r), finite}));
                centres.push_back(b);
            } else if (what < 76) { // a plane half-space, on a box face when there is a box
                Quadric<T> q;
                const int a = int(rng.below(3));
                const bool upper = rng.coin(); // inside is p_a < h (upper) or p_a > h
                double h = s * grid(rng, -8, 8);
                for (const Prim& p : solids)
                    if (!p.sphere && rng.coin()) h = upper ? p.hi[a] : p.lo[a];
                q.b[a] = upper ? T(0.5) : T(-0.5);
                q.c = static_cast<T>(upper ? -h : h);
                pool.push_back(k.shape.add_leaf(q));
                face_origin = s * grid_point(rng, -8, 8);
                face_origin[a] = h;
                have_face = true;
            } else if (what < 88) { // a sphere as a quadric, equal to a sphere leaf if possible
                Vec3<double> c = s * grid_point(rng, -8, 8);
                double r = s * grid(rng, 3, 12);
                for (const Prim& p : solids)
                    if (p.sphere && rng.coin()) {
                        c = p.c;
                        r = p.r;
                    }
                Quadric<T> q;
                q.qxx = q.qyy = q.qzz = T(1);
                q.b = to_t<T>(-c);
                q.c = static_cast<T>(glm::dot(c, c) - r * r);
                pool.push_back(k.shape.add_leaf(q));
                centres.push_back(c);
            } else { // unbounded: one-sheet / two-sheet hyperboloid or double cone about axis a
                const int a = int(rng.below(3));
                const Vec3<double> c = s * grid_point(rng, -4, 4);
                const std::uint64_t how = rng.below(3);
                const double k2 = s * s * grid(rng, 4, 32) * (how == 2 ? 0.0 : 1.0);
                Quadric<T> q;
                Vec3<double> diag(1);
                diag[a] = -1;
                if (how == 1) diag = -diag; // two sheets: -x² - y² + z² - k < 0 between them
                q.qxx = static_cast<T>(diag.x);
                q.qyy = static_cast<T>(diag.y);
                q.qzz = static_cast<T>(diag.z);
                q.b = to_t<T>(-diag * c);
                q.c = static_cast<T>(glm::dot(diag * c, c) - k2);
                pool.push_back(k.shape.add_leaf(q));
                centres.push_back(c);
            }
        }
        while (pool.size() > 1) {
            const std::size_t ia = rng.below(pool.size());
            const std::uint32_t a = pool[ia];
            pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(ia));
            const std::size_t ib = rng.below(pool.size());
            const std::uint64_t which = rng.below(4);
            const CsgOp op = which < 2 ? CsgOp::union_ : which == 2 ? CsgOp::intersection : CsgOp::difference;
            pool[ib] = k.shape.add_operation(op, a, pool[ib]);
        }
        // ---- ray ---------------------------------------------------------------------------------
        const std::uint64_t rk = rng.below(4);
        Ray<T> g;
        if (rk == 0) { // axis-parallel on the grid
            k.kind = CsgRayKind::axis;
            const int a = int(rng.below(3));
            const double dir = rng.coin() ? 1.0 : -1.0;
            Vec3<double> o = s * grid_point(rng, -12, 12);
            o[a] = -dir * s * 8;
            Vec3<double> d(0);
            d[a] = dir;
            g.origin = to_t<T>(o);
            g.direction = to_t<T>(d);
            signed_zeros(rng, g.direction);
        } else if (rk == 1 && have_face) { // from a point of a half-space's face, t_min = 0
            k.kind = CsgRayKind::on_surface;
            g.origin = to_t<T>(face_origin);
            g.direction = to_t<T>(rng.unit_vector());
        } else {
            k.kind = CsgRayKind::random;
            const Vec3<double> o = s * 6.0 * rng.unit_vector();
            const Vec3<double> c = centres.empty() ? Vec3<double>(0) : centres[rng.below(centres.size())];
            const Vec3<double> target = c + s * rng.in_box(-0.75, 0.75);
            g.origin = to_t<T>(o);
            g.direction = to_t<T>(target - o);
            if (rng.below(8) == 0) g.t_min = -std::numeric_limits<T>::infinity();
        }
        k.ray = g;
        out.push_back(k);
    }
    return out;
}

} // namespace rayproof::cases
