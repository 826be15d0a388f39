// conformance/cases/cell_cases.hpp — grid geometries and ray families for the exact cell-sequence
// conformance of grid and octree traversals (issue 5; docs/conformance.md "Grid and octree cell
// sequences").
//
// Deterministic for a seed (every family and precision draws from its own sub-seed); every value
// is built in double and rounded to T (pinned, see to_t), so the oracle judges exactly what a
// traversal receives. Geometries:
//   uniform   make_uniform_geometry over a box with non-dyadic corners, n³ cells: cell widths are
//             rounded, crossing parameters generic (family grid_<n>);
//   dyadic    n³ cells over [-1, 1] x [-0.5, 1.5] x [-2, 2] (n a power of two): every plane is
//             lo + k·h exactly, so rays can be aimed exactly through vertices and along edges and
//             lattice rays pass through many corners (family grid_<n>_aimed);
//   nonuniform a rectilinear grid with random gaps spanning four decades, including cells one
//             ulp wide (family grid_nonuniform);
//   flat      64 x 2 x 64 cells whose y extent is two ulps around 0.5 (family grid_flat).
// Ray kinds (CellRayKind) are mixed per family (cell_family_mix).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rayproof/box/box.hpp>
#include <rayproof/detail/float_bounds.hpp>
#include <rayproof/detail/materialize.hpp>
#include <rayproof/grid/geometry.hpp>
#include <rayproof/ray.hpp>

#include "planar_cases.hpp" // to_t, exact_aim
#include "rng.hpp"

namespace rayproof::cases {

/// How a ray of a cell family was made.
enum class CellRayKind : std::uint8_t {
    outside,         ///< origin outside (1.2–3 box diagonals away), aimed at a random inner point
    inside,          ///< origin uniform in the box, random direction, t_min 0 or -inf
    tmax_inside,     ///< like outside, but t_max (and sometimes t_min) inside the box
    long_ray,        ///< origin 20–200 diagonals away, through the centre region: the longest walks
    boundary_origin, ///< origin exactly on a plane b_k of one axis (or on the box face)
    signed_zero,     ///< one or two direction components +0 / -0, origin components -0 where 0
    vertex_aim,      ///< origin + 1·direction == a grid vertex exactly (exact_aim)
    edge_aim,        ///< origin + 1·direction == a point of a grid edge line exactly
    lattice,         ///< dyadic grids: origin on a vertex, direction (p, q, r)·h, t_max on a crossing
    in_plane,        ///< a zero direction component with the origin exactly on a plane (or edge line)
};

inline const char* cell_ray_kind_name(CellRayKind k)
{
    switch (k) {
    case CellRayKind::outside: return "outside";
    case CellRayKind::inside: return "inside";
    case CellRayKind::tmax_inside: return "tmax_inside";
    case CellRayKind::long_ray: return "long_ray";
    case CellRayKind::boundary_origin: return "boundary_origin";
    case CellRayKind::signed_zero: return "signed_zero";
    case CellRayKind::vertex_aim: return "vertex_aim";
    case CellRayKind::edge_aim: return "edge_aim";
    case CellRayKind::lattice: return "lattice";
    case CellRayKind::in_plane: return "in_plane";
    }
    return "?";
}

template <class T>
struct CellRayCase {
    Ray<T> ray;
    CellRayKind kind = CellRayKind::outside;
};

/// The geometry of a family.
enum class CellGeometryKind : std::uint8_t { uniform, dyadic, nonuniform, flat };

/// One family: name, geometry, nominal cells per axis (the chart's x), rays per precision at
/// scale 1.
struct CellFamilySpec {
    std::string name;
    CellGeometryKind geometry = CellGeometryKind::uniform;
    std::uint32_t n = 1;
    std::size_t base_rays = 0;
};

/// The grid families at scale 1: grid_<n> and grid_<n>_aimed for n = 1, 2, 8, 64, 256, 1024,
/// grid_nonuniform, grid_flat. Ray counts fall with n (a ray visits O(n) cells); they total
/// 1.032 M per precision (2.06 M rays over float and double; the octree families add 72 k).
inline std::vector<CellFamilySpec> cell_family_specs()
{
    std::vector<CellFamilySpec> out;
    const std::uint32_t sizes[] = {1, 2, 8, 64, 256, 1024};
    const std::size_t rays[] = {150000, 150000, 100000, 40000, 12000, 4000};
    for (int i = 0; i < 6; ++i) {
        out.push_back({"grid_" + std::to_string(sizes[i]), CellGeometryKind::uniform, sizes[i], rays[i]});
        out.push_back({"grid_" + std::to_string(sizes[i]) + "_aimed", CellGeometryKind::dyadic, sizes[i], rays[i]});
    }
    out.push_back({"grid_nonuniform", CellGeometryKind::nonuniform, 64, 60000});
    out.push_back({"grid_flat", CellGeometryKind::flat, 64, 60000});
    return out;
}

/// x rounded to T and pinned (GCC 12's SLP round-trip bug, see to_t).
template <class T>
T to_t1(double x)
{
    T r = static_cast<T>(x);
    detail::pin(r);
    return r;
}

/// The geometry of a family (the seed matters only for nonuniform).
template <class T>
GridGeometry<T> cell_family_geometry(const CellFamilySpec& spec, std::uint64_t seed)
{
    const std::uint32_t n = spec.n;
    switch (spec.geometry) {
    case CellGeometryKind::uniform: {
        Box<T> b;
        b.lo = to_t<T>(Vec3<double>(-1.37, -0.61, -2.03));
        b.hi = to_t<T>(Vec3<double>(1.91, 0.87, 1.49));
        return make_uniform_geometry(b, {n, n, n});
    }
    case CellGeometryKind::dyadic: {
        Box<T> b;
        b.lo = Vec3<T>(T(-1), T(-0.5), T(-2));
        b.hi = Vec3<T>(T(1), T(1.5), T(2));
        return make_uniform_geometry(b, {n, n, n}); // exact: (hi - lo)·k/n is dyadic
    }
    case CellGeometryKind::nonuniform: {
        Rng rng(sub_seed(seed, 501));
        GridGeometry<T> g;
        const std::uint32_t counts[3] = {n / 2 + 5, n / 8 + 1, n + 26};
        for (int a = 0; a < 3; ++a) {
            std::vector<T>& p = g.planes[std::size_t(a)];
            T x = to_t1<T>(rng.uniform(-2, -1));
            p.push_back(x);
            for (std::uint32_t k = 0; k < counts[a]; ++k) {
                const std::uint64_t kind = rng.below(10);
                T next;
                if (kind == 0) next = detail::next_up(x); // a cell one ulp wide
                else if (kind == 1) next = to_t1<T>(double(x) + 1e-7 * rng.uniform(1, 2));
                else next = to_t1<T>(double(x) + rng.log_uniform(-3, 0));
                if (!(next > x)) next = detail::next_up(x);
                p.push_back(next);
                x = next;
            }
            g.bounds.lo[a] = p.front();
            g.bounds.hi[a] = p.back();
        }
        return g;
    }
    case CellGeometryKind::flat: {
        GridGeometry<T> g;
        for (int a : {0, 2}) {
            Box<T> b;
            b.lo = Vec3<T>(T(-1));
            b.hi = Vec3<T>(T(1));
            const GridGeometry<T> u = make_uniform_geometry(b, {n, n, n});
            g.planes[std::size_t(a)] = u.planes[std::size_t(a)];
        }
        const T y0 = T(0.5), y1 = detail::next_up(y0), y2 = detail::next_up(y1);
        g.planes[1] = {y0, y1, y2};
        for (int a = 0; a < 3; ++a) {
            g.bounds.lo[a] = g.planes[std::size_t(a)].front();
            g.bounds.hi[a] = g.planes[std::size_t(a)].back();
        }
        return g;
    }
    }
    return {};
}

/// The ray-kind mix of a geometry: cumulative weights (out of 100) in CellRayKind order.
inline std::array<int, 10> cell_family_mix(CellGeometryKind g)
{
    //                 out  ins  tmax long bnd  zero vert edge latt plane
    if (g == CellGeometryKind::uniform) return {40, 25, 15, 8, 6, 6, 0, 0, 0, 0};
    if (g == CellGeometryKind::dyadic) return {5, 5, 5, 5, 8, 7, 20, 15, 20, 10};
    return {20, 15, 10, 5, 5, 10, 10, 5, 10, 10}; // lattice: vertex_aim unless the planes are a lattice
}

namespace detail_cells {

template <class T>
Vec3<double> lo_of(const GridGeometry<T>& g) { return Vec3<double>(g.bounds.lo); }
template <class T>
Vec3<double> hi_of(const GridGeometry<T>& g) { return Vec3<double>(g.bounds.hi); }

template <class T>
T random_plane(Rng& rng, const GridGeometry<T>& g, int a)
{
    const auto& p = g.planes[std::size_t(a)];
    return p[std::size_t(rng.below(p.size()))];
}

// A random T coordinate inside the box on axis a.
template <class T>
T inner(Rng& rng, const GridGeometry<T>& g, int a)
{
    return to_t1<T>(rng.uniform(double(g.bounds.lo[a]), double(g.bounds.hi[a])));
}

// A direction of random magnitude 2^[-6, 6] (scaled exactly: powers of two).
inline Vec3<double> random_direction(Rng& rng)
{
    const Vec3<double> u = rng.unit_vector();
    return std::ldexp(1.0, int(rng.below(13)) - 6) * u;
}

// The lattice spacing h_a when every plane of axis a is planes[0] + k·h_a exactly, else 0.
template <class T>
double lattice_step(const GridGeometry<T>& g, int a)
{
    const auto& p = g.planes[std::size_t(a)];
    const double h = double(p[1]) - double(p[0]);
    for (std::size_t k = 0; k < p.size(); ++k)
        if (double(p[k]) != double(p[0]) + double(k) * h) return 0;
    return h;
}

} // namespace detail_cells

/// One ray of the given kind for geometry g (falls back to vertex_aim where a kind does not apply,
/// and to outside where exact aiming fails; `kind` is updated to what was made).
template <class T>
Ray<T> cell_ray(Rng& rng, const GridGeometry<T>& g, CellRayKind& kind)
{
    using namespace detail_cells;
    constexpr T inf = std::numeric_limits<T>::infinity();
    const Vec3<double> lo = lo_of(g), hi = hi_of(g);
    const Vec3<double> center = 0.5 * (lo + hi);
    const double diag = glm::length(hi - lo);
    Ray<T> r;
    // Origin dist·diag from the centre, aimed at a random point of the centre region (`spread`
    // of the box); the direction scaled by 2^s, s in [-4, 4]. Returns the target's t, 2^-s.
    auto aimed_from_outside = [&](double dist_lo, double dist_hi, double spread) {
        const Vec3<double> u = rng.unit_vector();
        const double dist = rng.uniform(dist_lo, dist_hi) * diag;
        Vec3<double> target;
        for (int a = 0; a < 3; ++a) target[a] = center[a] + spread * (rng.uniform() - 0.5) * (hi[a] - lo[a]);
        const Vec3<double> o = center + dist * u;
        const int s = int(rng.below(9)) - 4;
        r.origin = to_t<T>(o);
        r.direction = to_t<T>((target - o) * std::ldexp(1.0, s));
        return std::ldexp(1.0, -s);
    };
    switch (kind) {
    case CellRayKind::outside:
        aimed_from_outside(1.2, 3, 1.0);
        if (rng.below(4) == 0) r.t_min = -inf;
        break;
    case CellRayKind::tmax_inside: {
        // The target (inside the box) sits at t_target; t_max around it, t_min sometimes past the entry.
        const double t_target = aimed_from_outside(1.2, 3, 1.0);
        r.t_max = to_t1<T>(t_target * rng.uniform(0.5, 1.5));
        if (rng.coin()) r.t_min = to_t1<T>(double(r.t_max) * rng.uniform(0.4, 0.95));
        break;
    }
    case CellRayKind::inside: {
        Vec3<double> o;
        for (int a = 0; a < 3; ++a) o[a] = rng.uniform(lo[a], hi[a]);
        r.origin = to_t<T>(o);
        r.direction = to_t<T>(random_direction(rng));
        if (rng.below(4) == 0) r.t_min = -inf;
        break;
    }
    case CellRayKind::long_ray:
        aimed_from_outside(20, 200, 0.2);
        break;
    case CellRayKind::boundary_origin: {
        Vec3<T> o;
        for (int a = 0; a < 3; ++a) o[a] = inner(rng, g, a);
        const int a = int(rng.below(3));
        const auto& p = g.planes[std::size_t(a)];
        o[a] = rng.below(4) == 0 ? (rng.coin() ? p.front() : p.back()) : random_plane(rng, g, a);
        r.origin = o;
        r.direction = to_t<T>(random_direction(rng));
        if (r.direction[a] == T(0)) r.direction[a] = T(1);
        break;
    }
    case CellRayKind::signed_zero: {
        const bool outside = rng.coin();
        if (outside) aimed_from_outside(1.2, 3, 1.0);
        else {
            Vec3<double> o;
            for (int a = 0; a < 3; ++a) o[a] = rng.uniform(lo[a], hi[a]);
            r.origin = to_t<T>(o);
            r.direction = to_t<T>(random_direction(rng));
        }
        const int zeros = 1 + int(rng.below(2));
        const int first = int(rng.below(3));
        for (int z = 0; z < zeros; ++z) {
            const int a = (first + z) % 3;
            r.direction[a] = rng.coin() ? T(0) : -T(0);
            // A resting axis outside the box would miss: keep the origin inside on that axis.
            if (!(g.bounds.lo[a] <= r.origin[a] && r.origin[a] <= g.bounds.hi[a])) r.origin[a] = inner(rng, g, a);
            if (rng.below(3) == 0) r.origin[a] = random_plane(rng, g, a);
        }
        for (int a = 0; a < 3; ++a) // origins -0 on a plane at 0
            if (r.origin[a] == T(0) && rng.coin()) r.origin[a] = -T(0);
        break;
    }
    case CellRayKind::in_plane: {
        Vec3<T> o;
        for (int a = 0; a < 3; ++a) o[a] = inner(rng, g, a);
        Vec3<double> d = random_direction(rng);
        const int a = int(rng.below(3));
        o[a] = random_plane(rng, g, a);
        d[a] = 0;
        if (rng.coin()) { // along an edge line: two axes on planes, one moving
            const int b = (a + 1 + int(rng.below(2))) % 3;
            o[b] = random_plane(rng, g, b);
            d[b] = 0;
        }
        // Start outside along the moving axes half of the time.
        if (rng.coin()) {
            for (int k = 0; k < 3; ++k)
                if (d[k] != 0) o[k] = to_t1<T>(double(o[k]) - d[k] * diag * rng.uniform(1, 3) / std::abs(d[k]) * 0.5);
        }
        r.origin = o;
        r.direction = to_t<T>(d);
        for (int k = 0; k < 3; ++k)
            if (r.direction[k] == T(0) && rng.coin()) r.direction[k] = -T(0);
        if (r.direction.x == T(0) && r.direction.y == T(0) && r.direction.z == T(0)) r.direction[(a + 2) % 3] = T(1);
        break;
    }
    case CellRayKind::lattice: {
        double h[3];
        bool ok = true;
        for (int a = 0; a < 3; ++a) ok = ok && (h[a] = lattice_step(g, a)) != 0;
        if (!ok) {
            kind = CellRayKind::vertex_aim;
            return cell_ray(rng, g, kind);
        }
        // Origin on a (possibly virtual, outside) lattice vertex; direction (p, q, r)·h·2^s.
        Vec3<double> o, d;
        for (int a = 0; a < 3; ++a) {
            const auto n = std::int64_t(g.planes[std::size_t(a)].size()) - 1;
            const std::int64_t k = std::int64_t(rng.below(std::uint64_t(n + 7))) - 3;
            o[a] = double(g.planes[std::size_t(a)][0]) + double(k) * h[a];
            d[a] = double(std::int64_t(rng.below(9)) - 4) * h[a];
        }
        if (d.x == 0 && d.y == 0 && d.z == 0) d[int(rng.below(3))] = h[0];
        const double s = std::ldexp(1.0, int(rng.below(5)) - 2);
        r.origin = to_t<T>(o);
        r.direction = to_t<T>(d * s);
        const std::uint64_t tk = rng.below(4);
        if (tk == 0) r.t_max = to_t1<T>(double(1 + rng.below(8)) / s); // on a lattice vertex
        else if (tk == 1) r.t_min = to_t1<T>(double(1 + rng.below(4)) / s);
        else if (tk == 2) r.t_min = -inf;
        for (int a = 0; a < 3; ++a)
            if (r.direction[a] == T(0) && rng.coin()) r.direction[a] = -T(0);
        break;
    }
    case CellRayKind::vertex_aim:
    case CellRayKind::edge_aim: {
        Vec3<double> target;
        for (int a = 0; a < 3; ++a) target[a] = double(random_plane(rng, g, a));
        if (kind == CellRayKind::edge_aim) {
            const int a = int(rng.below(3));
            target[a] = double(inner(rng, g, a));
        }
        const std::optional<Ray<T>> a = exact_aim<T>(rng, target, rng.uniform(0.05, 3) * diag);
        if (!a) {
            kind = CellRayKind::outside;
            return cell_ray(rng, g, kind);
        }
        r = *a;
        if (rng.below(4) == 0) r.t_max = T(1); // ends exactly on the vertex / edge
        else if (rng.below(6) == 0) r.t_min = T(1); // starts there
        break;
    }
    }
    return r;
}

/// `count` rays for geometry g with the family's mix, deterministic for (seed, stream).
template <class T>
std::vector<CellRayCase<T>> cell_rays(const GridGeometry<T>& g, CellGeometryKind geometry, std::size_t count,
                                      std::uint64_t seed, std::uint64_t stream)
{
    Rng rng(sub_seed(seed, stream));
    const std::array<int, 10> mix = cell_family_mix(geometry);
    std::vector<CellRayCase<T>> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const int u = int(rng.below(100));
        int k = 0, acc = 0;
        for (; k < 10; ++k) {
            acc += mix[std::size_t(k)];
            if (u < acc) break;
        }
        CellRayCase<T> c;
        c.kind = static_cast<CellRayKind>(k < 10 ? k : 0);
        c.ray = cell_ray(rng, g, c.kind);
        out.push_back(c);
    }
    return out;
}

/// Primitive boxes for the octree families: `count` small boxes, three quarters clustered around
/// a few centres (deep leaves there) and a quarter spread over [-1, 1]³ (shallow leaves).
template <class T>
std::vector<Box<T>> octree_boxes(std::size_t count, std::uint64_t seed)
{
    Rng rng(sub_seed(seed, 601));
    std::vector<Vec3<double>> centres;
    for (int c = 0; c < 5; ++c) centres.push_back(rng.in_box(-0.8, 0.8));
    std::vector<Box<T>> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        Vec3<double> p;
        double r;
        if (rng.below(4) != 0) {
            const Vec3<double>& c = centres[std::size_t(rng.below(centres.size()))];
            p = c + rng.in_ball(0.08);
            r = rng.log_uniform(-3.5, -2.5);
        } else {
            p = rng.in_box(-1, 1);
            r = rng.log_uniform(-2.5, -1.5);
        }
        Box<T> b;
        b.lo = to_t<T>(p - Vec3<double>(r));
        b.hi = to_t<T>(p + Vec3<double>(r));
        out.push_back(b);
    }
    return out;
}

/// The finest-level grid of an octree with root cube [lo, lo + side]³ and 2^depth cells per axis:
/// plane k is lo + k·side/2^depth (exact by the octree's root rule).
template <class T>
GridGeometry<T> octree_finest_geometry(const Box<T>& root, unsigned depth)
{
    return make_uniform_geometry(root, {1u << depth, 1u << depth, 1u << depth});
}

} // namespace rayproof::cases
