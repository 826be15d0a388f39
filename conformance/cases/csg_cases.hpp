// conformance/cases/csg_cases.hpp — the "csg" case family: random CSG trees of spheres and boxes
// with exact coincidences, and rays aimed at their decision boundaries.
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

} // namespace rayproof::cases
