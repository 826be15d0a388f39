// conformance/oracle/planar_oracle.hpp — the exact oracle for planes, polygons, triangles, boxes
// and triangle meshes (issue 3).
//
// Independent of lib/, in the style of sphere_oracle.hpp: every decision is exact
// (CGAL::Interval_nt filters under a controlled SSE rounding mode, falling back to exact
// arithmetic — CGAL::Mpzf for ring expressions, CGAL::Gmpq for quotients — only when an interval
// does not prove a sign), every reported parameter is an exact rational (an ExactRoot with
// sqrt_sign() == 0), so ulp_error(), within() and compare() from sphere_oracle.hpp apply as is.
//
// Common semantics (those of rayproof's ray.hpp and the shape headers):
//   ray       p(t) = e + t·d; a hit counts only for t in (t_min', t_max'] with the clamp
//             t_min' = max(t_min, -maxT), t_max' = min(t_max, maxT), maxT = FLT_MAX for float32
//             cases and DBL_MAX for float64 cases. The ray is invalid (expected answer: miss) when
//             a NaN is anywhere, an origin or direction component is infinite, the direction is
//             zero (±0 components) or !(t_min < t_max). Infinite t_min / t_max are allowed.
//   values    every input is used exactly as the double given (float values widened exactly);
//             for a float32 case the non-NaN, finite values of the single-shape functions (and
//             the ray's values for solve_mesh) must be floats, else std::invalid_argument.
//   t         the exact rational ray parameter of the reported point.
//
// Floating-point environment: as for the sphere oracle, every entry point runs its filters in
// its own SSE mode (upward rounding, gradual underflow) and its exact parts in round-to-nearest,
// and restores the caller's control register on return: the caller's rounding mode and FTZ/DAZ
// change no result. Functions are reentrant; a MeshIndex may be shared by threads (read only).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <CGAL/Gmpq.h>

#include "sphere_oracle.hpp"

namespace rayproof::oracle {

/// A point or vector given by three exact doubles.
using Point3 = std::array<double, 3>;

/// The ray of one case: exact values of precision T (float values widened exactly).
struct RayInput {
    double origin[3];
    double direction[3];
    double t_min;
    double t_max;
};

/// Exact answer class of a planar query: invalid input (expected: miss), valid miss, or hit.
enum class PlanarVerdict { invalid, miss, hit };

/// Which faces a plane or polygon query reports: both, or only front faces (direction·normal < 0).
enum class Faces { both, front };

/// The plane {p : normal·p + d = 0}; valid iff all four values are finite and normal != 0.
struct PlaneInput {
    double normal[3];
    double d;
};

/// Exact validity of the ray (rule "ray" above). No precision check.
bool is_valid(const RayInput& ray);
/// Exact validity of the plane: finite normal and d, normal not the zero vector (±0 components).
bool is_valid(const PlaneInput& plane);

// ---- plane ----------------------------------------------------------------------------------

/// Exact answer for a ray–plane case. `t` and `front_face` are meaningful only for hits.
struct PlaneAnswer {
    PlanarVerdict verdict = PlanarVerdict::invalid;
    ExactRoot t;             ///< exactly -(d + n·e)/(n·d), rational
    bool front_face = false; ///< n·direction < 0 exactly
};

/// The exact verdict of ray vs plane. Invalid when the ray or the plane is invalid. A miss when
/// n·direction == 0 exactly (parallel rays, including rays lying in the plane), when the exact
/// t = -(d + n·e)/(n·d) is outside (t_min', t_max'], or, with Faces::front, when n·d > 0.
/// Exact: the signs of n·d, (num - t_min'·den)·sign(den) and (num - t_max'·den)·sign(den)
/// (num = -(d + n·e), den = n·d) come from Interval_nt enclosures when those prove them, from
/// exact Mpzf evaluation otherwise. Throws std::invalid_argument as described in "values".
PlanarVerdict classify_plane(const RayInput& ray, const PlaneInput& plane, Faces faces, Precision precision);
/// As classify_plane, plus the exact rational t and the face for hits.
PlaneAnswer solve_plane(const RayInput& ray, const PlaneInput& plane, Faces faces, Precision precision);

// ---- polygon --------------------------------------------------------------------------------

/// The dominant axis of a normal: the index of the largest |n_k|, ties to the lowest index
/// (exact comparisons of doubles). -1 if a component is NaN.
int dominant_axis(const double normal[3]);

/// The normative crossing test (context "polygon edge rule", W. R. Franklin's pnpoly) on the
/// exact point (x, y) and the 2D vertices, evaluated exactly in rationals: true iff an odd number
/// of edges (a, b) (consecutive vertices and the closing edge) satisfy (a.y > y) != (b.y > y) and
/// s·(x - a.x)·(b.y - a.y) < s·(y - a.y)·(b.x - a.x), s = sign(b.y - a.y). Fewer than 3 vertices:
/// false. Vertices must be finite (std::invalid_argument otherwise).
bool point_in_polygon_exact(const CGAL::Gmpq& x, const CGAL::Gmpq& y, const std::vector<std::array<double, 2>>& vertices);
/// The same test after the normative projection: drop the dominant axis k of `normal` (which must
/// be finite and non-zero, else std::invalid_argument) from the point and the vertices, keeping
/// the other two coordinates in increasing index order. The point's k-coordinate is ignored (it
/// is not required to lie on any plane).
bool point_in_polygon_exact(const std::array<CGAL::Gmpq, 3>& point, const double normal[3],
                            const std::vector<Point3>& vertices);

/// Exact answer for a ray–polygon case. `t`, `front_face` and `point` are meaningful for hits.
struct PolygonAnswer {
    PlanarVerdict verdict = PlanarVerdict::invalid;
    ExactRoot t;                      ///< exact rational plane parameter
    bool front_face = false;          ///< n·direction < 0 exactly
    int axis = -1;                    ///< the dominant axis of the plane normal (valid planes)
    std::array<CGAL::Gmpq, 3> point;  ///< the exact hit point e + t·d
};

/// Exact verdict of ray vs polygon (plane, vertices): invalid for an invalid ray or plane, fewer
/// than 3 vertices or a non-finite vertex coordinate; otherwise a hit iff the plane query (with
/// `faces`) hits and the exact hit point is inside by point_in_polygon_exact (normative edge
/// rule: shared edges and vertices of polygons tiling a plane belong to exactly one of them).
/// Exact: per edge, the comparisons of the crossing test use interval enclosures of the hit
/// point when they decide, the exact rational point otherwise.
PlanarVerdict classify_polygon(const RayInput& ray, const PlaneInput& plane, const std::vector<Point3>& vertices,
                               Faces faces, Precision precision);
/// As classify_polygon, plus the exact t, face and point for hits.
PolygonAnswer solve_polygon(const RayInput& ray, const PlaneInput& plane, const std::vector<Point3>& vertices,
                            Faces faces, Precision precision);

// ---- triangle -------------------------------------------------------------------------------

/// Exact answer for a ray–triangle case. With w0 = d·((v1-e)×(v2-e)), w1 = d·((v2-e)×(v0-e)),
/// w2 = d·((v0-e)×(v1-e)) and S = w0 + w1 + w2 = d·N (N = (v1-v0)×(v2-v0)), the line meets the
/// plane at the point with barycentric weights (w0, w1, w2)/S.
struct TriangleAnswer {
    PlanarVerdict verdict = PlanarVerdict::invalid;
    ExactRoot t;             ///< exactly N·(v0 - e)/(d·N), rational (hits)
    ExactRoot u, v;          ///< exact barycentric weights of v1 and v2: p = (1-u-v) v0 + u v1 + v v2 (hits)
    bool front_face = false; ///< d·N < 0 exactly (hits)
    bool edge_on = false;    ///< d·N == 0 exactly for a non-degenerate triangle (a miss)
    bool degenerate = false; ///< N == 0 exactly: collinear or coincident vertices (a miss)
};

/// Exact verdict of ray vs the closed triangle (v0, v1, v2): invalid for an invalid ray or a
/// non-finite vertex coordinate; a miss for a degenerate triangle (N == 0 exactly) and for an
/// edge-on ray (d·N == 0 exactly, whether or not the line lies in the plane); otherwise a hit iff
/// w0, w1, w2 all have the sign of S or are 0 (edges and vertices belong to the triangle) and
/// t = T/S lies in (t_min', t_max'] (T = N·(v0 - e) = det[v0-e, v1-e, v2-e]). Exact: the signs of
/// w_k, T - t_min'·S and T - t_max'·S from Interval_nt enclosures when they decide, exact Mpzf
/// determinants of the original values otherwise (so rays through edges and vertices are exact).
PlanarVerdict classify_triangle(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                                Precision precision);
/// As classify_triangle, plus exact t, barycentrics, face and the edge_on / degenerate flags.
TriangleAnswer solve_triangle(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                              Precision precision);
/// True iff the segment {e + t·d : t in (t_min', t_max']} meets the closed, non-degenerate
/// triangle as a point set, including contacts of an edge-on ray lying in the triangle's plane
/// (which solve_triangle calls a miss). False for invalid input and degenerate triangles. Exact
/// (coplanar case: the parameter interval of the line inside the triangle is clipped in
/// rationals, in the projection dropping the dominant axis of N).
bool triangle_meets_exact(const RayInput& ray, const Point3& v0, const Point3& v1, const Point3& v2,
                          Precision precision);

// ---- box ------------------------------------------------------------------------------------

/// An exact extended rational: -inf (infinity = -1), a rational value (infinity = 0), or +inf.
struct ExtendedRational {
    int infinity = 0;
    ExactRoot value; ///< meaningful when infinity == 0
};

/// Exact answer for a ray–box case. For an axis k with d_k != 0 the slab parameters are
/// (lo_k - e_k)/d_k and (hi_k - e_k)/d_k (±inf for infinite bounds), near = the smaller; an axis
/// with d_k == 0 (+0 or -0) constrains nothing when lo_k <= e_k <= hi_k and empties the line's
/// intersection otherwise. enter = max of the nears, exit = min of the fars.
struct BoxAnswer {
    PlanarVerdict verdict = PlanarVerdict::invalid; ///< hit: the segment (t_min', t_max'] meets the closed box
    bool line_meets = false;   ///< the whole line meets the box (no empty slab, enter <= exit)
    ExtendedRational enter;    ///< exact entry parameter (when line_meets)
    ExtendedRational exit;     ///< exact exit parameter (when line_meets)
    bool from_inside = false;  ///< hit with enter <= t_min': the segment starts in the box
    bool boundary = false;     ///< a first boundary point exists in (t_min', t_max'] (below)
    ExactRoot t;               ///< enter if enter > t_min', else exit; only when boundary
    /// Faces containing the exact point e + t·d (when boundary): bit 2k for lo_k, 2k+1 for hi_k.
    unsigned faces = 0;
};

/// Exact verdict "the segment (t_min', t_max'] meets the closed box [lo, hi]": invalid for an
/// invalid ray or a NaN bound; ±inf bounds are allowed; lo_k > hi_k in any axis (an empty box) is
/// a valid miss. Exact: the pairwise comparisons near_i <= far_j, far_j > t_min',
/// near_i <= t_max' (and lo_k <= e_k <= hi_k for zero components) are decided by interval
/// enclosures when possible, by exact Mpzf cross-multiplication otherwise.
PlanarVerdict classify_box(const RayInput& ray, const double lo[3], const double hi[3], Precision precision);
/// As classify_box, plus exact enter/exit and the first boundary point: enter when the segment
/// starts outside (enter > t_min'), else exit, provided it is <= t_max'. For a segment inside a
/// face plane this is the slab entry/exit, not the infimum of its boundary points.
BoxAnswer solve_box(const RayInput& ray, const double lo[3], const double hi[3], Precision precision);
/// Node-test conformance: true iff the segment meets the closed box, the segment being
/// (t_min', t_max'] (closed_segment = false, as classify_box) or [t_min', t_max'] (true).
/// False for invalid input. Exact.
bool box_overlaps_exact(const RayInput& ray, const double lo[3], const double hi[3], Precision precision,
                        bool closed_segment = false);

// ---- triangle mesh --------------------------------------------------------------------------

/// Vertices (x, y, z per vertex) and triangles (three vertex indices each).
struct MeshInput {
    std::vector<double> xyz;
    std::vector<std::uint32_t> tri;
};

namespace detail {
struct MeshBvh;
struct MeshAccess;
} // namespace detail

/// A MeshInput validated once, with a bounding-volume hierarchy whose node boxes are the exact
/// component-wise min/max of their triangles' vertex doubles. Triangles with a non-finite vertex
/// coordinate or exact zero area are never hit and are not part of the surface. Build once per
/// mesh (O(n log n)); immutable afterwards, shareable between threads.
class MeshIndex {
public:
    /// Throws std::invalid_argument when xyz.size() or tri.size() is not a multiple of 3, an
    /// index is out of range, or there are more than INT_MAX triangles.
    explicit MeshIndex(MeshInput mesh);
    const MeshInput& mesh() const noexcept { return mesh_; }
    std::size_t size() const noexcept { return mesh_.tri.size() / 3; }
    /// True iff triangle i can be hit: finite vertices and N != 0 exactly.
    bool hittable(std::size_t i) const noexcept { return hittable_[i] != 0; }
    /// Number of BVH nodes (diagnostics).
    std::size_t node_count() const noexcept;

private:
    MeshInput mesh_;
    std::vector<unsigned char> hittable_;
    std::shared_ptr<const detail::MeshBvh> bvh_;
    friend struct detail::MeshAccess;
};

/// Exact closest hit of one ray over a mesh.
struct MeshAnswer {
    PlanarVerdict verdict = PlanarVerdict::invalid;  ///< hit iff index >= 0
    int index = -1;            ///< the closest triangle, lowest index on exact ties
    ExactRoot t;               ///< its exact rational t (hits)
    ExactRoot u, v;            ///< its exact barycentrics (weights of its 2nd and 3rd vertex)
    bool front_face = false;   ///< its d·N < 0 exactly
    /// Every triangle whose own triangle hit (solve_triangle semantics) is at exactly t, sorted
    /// ascending (index is the first); several when the ray meets a shared edge or vertex, or
    /// duplicated faces.
    std::vector<std::uint32_t> hits_at_t;
    /// The segment (t_min', t_max'] meets the closed surface (the union of the hittable closed
    /// triangles), including edge-on contacts within a triangle's plane; true whenever index >= 0.
    bool crosses = false;
    /// The local crossing degree at the closest contact (hits): the winding number of the
    /// surface around the ray there, Σ over hits_at_t of detail::perturbed_crossing (exact,
    /// Simulation of Simplicity). Non-zero: the ray passes through the surface at t (a miss there
    /// is a hole); 0: it only touches it (a silhouette edge or vertex seen from outside).
    int degree = 0;
};

/// The closest triangle hit (triangle semantics of solve_triangle per triangle) in (t_min', t_max']
/// and its exact t; all triangles hit at exactly that t; whether the segment meets the surface.
/// Exact: a subtree is skipped only when its box is proven (upward-rounded slab bounds) disjoint
/// from the closed segment [t_min', t], t an upper bound of the best t so far (or t_max'); each
/// triangle is classified by the filtered exact test of classify_triangle on (t_min', t]; t values
/// are compared through enclosures, exactly (Mpzf cross-multiplication) when those overlap.
/// Mesh values are used as given; `precision` selects the clamp and, for float32, requires the
/// ray's non-NaN values to be floats (else std::invalid_argument).
MeshAnswer solve_mesh(const RayInput& ray, const MeshIndex& mesh, Precision precision);

} // namespace rayproof::oracle
