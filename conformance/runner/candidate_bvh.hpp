// conformance/runner/candidate_bvh.hpp — the harness's culling for the watertightness runs: which
// triangles of a large mesh a method is evaluated on, per ray.
//
// A method is judged on every triangle whose bounding box, inflated by `margin`, the ray meets
// by the robust slab test (no false misses for the exact ray). A method can only hit a triangle
// the exact ray passes within rounding distance of; the margin (2^-18 of the mesh extent, far
// above the error of any float method: γ_10 ≈ 2^-20.7 relative) keeps every such triangle.
// Median-split BVH, leaves of up to 8 triangles. Not library code: the harness's own tool.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

#include <rayproof/box/intersect.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>

namespace rayproof::conformance {

template <class T>
class CandidateBvh {
public:
    CandidateBvh(const TriangleMesh<T>& mesh, double margin_fraction)
    {
        const std::size_t n = mesh.triangles.size();
        boxes_.resize(n);
        Box<double> all;
        for (std::size_t i = 0; i < n; ++i) {
            Box<double>& b = boxes_[i];
            for (std::uint32_t v : mesh.triangles[i]) {
                if (v >= mesh.vertices.size()) continue;
                const Vec3<double> p(mesh.vertices[v]);
                b.lo = glm::min(b.lo, p);
                b.hi = glm::max(b.hi, p);
            }
            all.lo = glm::min(all.lo, b.lo);
            all.hi = glm::max(all.hi, b.hi);
        }
        const Vec3<double> ext = all.hi - all.lo;
        const double margin = margin_fraction * std::max(std::max(ext.x, ext.y), ext.z);
        for (Box<double>& b : boxes_) {
            b.lo -= margin;
            b.hi += margin;
        }
        order_.resize(n);
        std::iota(order_.begin(), order_.end(), 0u);
        if (n > 0) build(0, n);
    }

    /// Appends to `out` the triangles whose inflated box the ray meets.
    void candidates(const Ray<T>& ray, std::vector<std::uint32_t>& out) const
    {
        if (nodes_.empty()) return;
        Ray<double> r;
        r.origin = Vec3<double>(ray.origin);
        r.direction = Vec3<double>(ray.direction);
        r.t_min = double(ray.t_min);
        r.t_max = double(ray.t_max);
        const RaySlabs<double> s = make_ray_slabs(r);
        std::uint32_t stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& nd = nodes_[stack[--top]];
            if (!slab_test(s, nd.box, box_method::robust)) continue;
            if (nd.count > 0) {
                for (std::uint32_t k = 0; k < nd.count; ++k) out.push_back(order_[nd.first + k]);
            } else if (top + 2 <= 128) {
                stack[top++] = nd.first;
                stack[top++] = nd.first + 1;
            }
        }
    }

private:
    struct Node {
        Box<double> box;
        std::uint32_t first = 0, count = 0; // leaf: order_[first, first+count); inner: children first, first+1
    };
    std::vector<Box<double>> boxes_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;

    void build(std::size_t begin, std::size_t end)
    {
        nodes_.emplace_back();
        build_node(0, begin, end, 0);
    }

    void build_node(std::size_t index, std::size_t begin, std::size_t end, int depth)
    {
        Box<double> b;
        for (std::size_t i = begin; i < end; ++i) {
            b.lo = glm::min(b.lo, boxes_[order_[i]].lo);
            b.hi = glm::max(b.hi, boxes_[order_[i]].hi);
        }
        nodes_[index].box = b;
        if (end - begin <= 8 || depth > 60) {
            nodes_[index].first = static_cast<std::uint32_t>(begin);
            nodes_[index].count = static_cast<std::uint32_t>(end - begin);
            return;
        }
        const Vec3<double> ext = b.hi - b.lo;
        const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        const std::size_t mid = begin + (end - begin) / 2;
        std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin), order_.begin() + static_cast<std::ptrdiff_t>(mid),
                         order_.begin() + static_cast<std::ptrdiff_t>(end), [&](std::uint32_t x, std::uint32_t y) {
                             return boxes_[x].lo[axis] + boxes_[x].hi[axis] < boxes_[y].lo[axis] + boxes_[y].hi[axis];
                         });
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_[index].first = left;
        nodes_[index].count = 0;
        nodes_.emplace_back();
        nodes_.emplace_back();
        build_node(left, begin, mid, depth + 1);
        build_node(left + 1, mid, end, depth + 1);
    }
};

} // namespace rayproof::conformance
