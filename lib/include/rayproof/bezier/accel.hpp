// rayproof/bezier/accel.hpp — the per-patch bounding hierarchy of Martin et al.: boxes of
// sub-patches, refined until flat, built once per patch.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "rayproof/bezier/patch.hpp"
#include "rayproof/box/box.hpp"
#include "rayproof/detail/bezier_casteljau.hpp"
#include "rayproof/detail/float_bounds.hpp"

namespace rayproof {

namespace detail {
/// A leaf's Newton window extends at most this many leaf widths beyond its domain (make_leaf).
inline constexpr int bezier_window_max_factor = 2;
} // namespace detail

/// Build parameters of BezierPatchAccel.
struct BezierAccelOptions {
    /// A sub-patch becomes a leaf when its flatness — the largest ‖Q_ij - L_ij‖∞ between its
    /// control points Q_ij and the bilinear interpolant L of its four corners at (i/3, j/3), which
    /// bounds the distance between the sub-patch and that bilinear quad — is at most `flatness`
    /// times its control box's largest extent. Measured on the teapot (docs/numerics_bezier.md):
    /// 1/16 gives 46-556 leaves per patch (4826 in all, depth <= 5); coarser leaves make Newton
    /// miss near-tangent roots more often (1/8: 1298 leaves, 5x the misses).
    double flatness = 1.0 / 16.0;
    /// Leaves are at depth <= max_depth (4^max_depth leaves at most); 0..10.
    int max_depth = 6;
};

/// A bicubic patch prepared for ray queries (W. Martin, E. Cohen, R. Fish, P. Shirley, "Practical
/// Ray Tracing of Trimmed NURBS Surfaces", JGT 5(1), 2000, §3.1): a quadtree over the parameter
/// domain whose nodes carry a box that provably contains their exact sub-patch, and whose leaves
/// are flat enough (BezierAccelOptions) for Newton's method seeded at the leaf centre.
///
/// Boxes: each node's sub-patch is obtained by repeated halving (split_u/split_v); a leaf's box is
/// the box of its computed control points grown by the rounding bound of the 2k halvings that
/// produced them (depth k): ((1+3u)^(2k) - 1)·M + 6kη <= γ_{6k}·M + 6kη, M = max |coordinate|,
/// rounded outward. It therefore contains the exact control points of the exact sub-patch, hence
/// (convex hull property) the exact sub-patch. An inner node's box is the union of its children's.
/// An invalid patch (NaN/Inf control point) gives an accel with valid = false: never hit.
template <class T>
struct BezierPatchAccel {
    struct Node {
        Box<T> box;
        T u0 = T(0), u1 = T(1), v0 = T(0), v1 = T(1); // parameter domain (dyadic, exact)
        std::uint32_t first_child = 0; // children: nodes[first_child .. first_child + child_count - 1]
        std::uint32_t child_count = 0; // 0 (leaf) or 4
        std::uint32_t depth = 0;       // levels below the root
        std::uint32_t halvings = 0;    // 1D halvings from the root's net to this node's (2·depth)
        T window_u = T(0), window_v = T(0); // leaves: Newton's window margin in u and v (make_leaf)
        std::array<Vec3<T>, 4> corners{}; // computed S at (u0,v0), (u1,v0), (u0,v1), (u1,v1)
        bool leaf() const noexcept { return child_count == 0; }
    };

    BicubicPatch<T> patch{};
    detail::BezierNet<Vec3<T>, 3, 4> hodograph_u{}; // P[i+1][j] - P[i][j]
    detail::BezierNet<Vec3<T>, 4, 3> hodograph_v{}; // P[i][j+1] - P[i][j]
    std::vector<Node> nodes;                        // nodes[0] is the root (domain [0, 1]²)
    T scale = T(0);                                 // max_abs_coordinate(patch)
    std::uint32_t leaf_count = 0;
    std::uint32_t max_leaf_depth = 0;
    bool valid = false;

    BezierPatchAccel() = default;

    /// Builds the hierarchy. Throws std::invalid_argument for options outside their range.
    explicit BezierPatchAccel(const BicubicPatch<T>& p, BezierAccelOptions options = {})
        : patch(p)
    {
        if (!(options.flatness > 0.0) || options.max_depth < 0 || options.max_depth > 10)
            throw std::invalid_argument("BezierAccelOptions: flatness must be > 0, max_depth in 0..10");
        valid = is_valid(p);
        if (!valid) return;
        hodograph_u = detail::hodograph_u(p);
        hodograph_v = detail::hodograph_v(p);
        scale = max_abs_coordinate(p);
        nodes.emplace_back();
        build(0, p, options);
    }

private:
    static T flatness_of(const BicubicPatch<T>& q, T& extent) noexcept
    {
        const Box<T> b = bounding_box(q);
        const Vec3<T> e = b.hi - b.lo;
        extent = std::max(std::max(e.x, e.y), e.z);
        T dev = T(0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                const T s = T(i) / T(3), t = T(j) / T(3);
                const Vec3<T> l = detail::bezier_lerp(detail::bezier_lerp(q.P[0][0], q.P[3][0], s),
                                                      detail::bezier_lerp(q.P[0][3], q.P[3][3], s), t);
                const Vec3<T> d = q.P[i][j] - l;
                dev = std::max(dev, std::max(std::max(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z)));
            }
        return dev;
    }

    // The longest control polygon along u (over the columns) and along v (over the rows), in the
    // max-norm: the leaf's object-space extents in the two parameter directions.
    static void polygon_extents(const BicubicPatch<T>& q, T& eu, T& ev) noexcept
    {
        eu = ev = T(0);
        const auto len = [](const Vec3<T>& d) { return std::max(std::max(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z)); };
        for (int k = 0; k < 4; ++k) {
            T lu = T(0), lv = T(0);
            for (int m = 0; m < 3; ++m) {
                lu += len(q.P[m + 1][k] - q.P[m][k]);
                lv += len(q.P[k][m + 1] - q.P[k][m]);
            }
            eu = std::max(eu, lu);
            ev = std::max(ev, lv);
        }
    }

    void build(std::uint32_t index, const BicubicPatch<T>& q, const BezierAccelOptions& options)
    {
        const Node self = nodes[index];
        nodes[index].corners = {q.P[0][0], q.P[3][0], q.P[0][3], q.P[3][3]};
        T extent;
        const T dev = flatness_of(q, extent);
        if (self.depth >= static_cast<std::uint32_t>(options.max_depth) || !(dev > T(options.flatness) * extent)) {
            make_leaf(index, q);
            return;
        }
        // Quadtree: halve in u, then both halves in v.
        const T um = (self.u0 + self.u1) * T(0.5), vm = (self.v0 + self.v1) * T(0.5);
        const auto hu = split_u(q);
        const auto lo = split_v(hu.first), hi = split_v(hu.second);
        const BicubicPatch<T>* sub[4] = {&lo.first, &lo.second, &hi.first, &hi.second};
        const std::uint32_t first = static_cast<std::uint32_t>(nodes.size());
        nodes[index].first_child = first;
        nodes[index].child_count = 4;
        for (int c = 0; c < 4; ++c) {
            Node n;
            n.u0 = c < 2 ? self.u0 : um;
            n.u1 = c < 2 ? um : self.u1;
            n.v0 = (c % 2 == 0) ? self.v0 : vm;
            n.v1 = (c % 2 == 0) ? vm : self.v1;
            n.depth = self.depth + 1;
            n.halvings = self.halvings + 2;
            nodes.push_back(n);
        }
        Box<T> b;
        for (std::uint32_t c = 0; c < 4; ++c) {
            build(first + c, *sub[c], options);
            const Box<T>& cb = nodes[first + c].box;
            for (int k = 0; k < 3; ++k) {
                b.lo[k] = std::min(b.lo[k], cb.lo[k]);
                b.hi[k] = std::max(b.hi[k], cb.hi[k]);
            }
        }
        nodes[index].box = b;
    }

    void make_leaf(std::uint32_t index, const BicubicPatch<T>& q)
    {
        Node& leaf = nodes[index];
        // The computed control box grown by the bound of the node's halvings h:
        // ((1+3u)^h - 1)·M + 3hη <= γ_3h·M + 3hη, taken as γ_(3h+1)·M + (3h+1)η, rounded outward.
        const int n = 3 * static_cast<int>(leaf.halvings) + 1;
        const T pad = detail::gamma<T>(n) * scale + T(n) * detail::underflow_eta<T>();
        Box<T> b = bounding_box(q);
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = detail::next_down(b.lo[k] - pad);
            b.hi[k] = detail::next_up(b.hi[k] + pad);
        }
        leaf.box = b;
        // Newton's window: the domain grown on every side by the leaf's object-space diameter
        // D = max(eu, ev) expressed in each parameter, i.e. by w_u·D/eu and w_v·D/ev, clamped to
        // [1, bezier_window_max_factor] leaf widths (a leaf thin in u gets more room in u).
        T eu, ev;
        polygon_extents(q, eu, ev);
        const T diam = std::max(eu, ev), cap = T(detail::bezier_window_max_factor);
        const auto factor = [&](T e) { return e > T(0) ? std::min(cap, std::max(T(1), diam / e)) : cap; };
        leaf.window_u = (leaf.u1 - leaf.u0) * factor(eu);
        leaf.window_v = (leaf.v1 - leaf.v0) * factor(ev);
        ++leaf_count;
        max_leaf_depth = std::max(max_leaf_depth, leaf.depth);
    }
};

} // namespace rayproof
