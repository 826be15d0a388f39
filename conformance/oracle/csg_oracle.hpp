// conformance/oracle/csg_oracle.hpp — the exact oracle for CSG trees of spheres, boxes, general
// quadrics, infinite cylinders and ellipsoids (issue 4): exact span lists from exact primitive
// roots, combined by rayproof's sweep.
//
// Independent of lib/, in the style of sphere_oracle.hpp and planar_oracle.hpp: every decision is
// exact, every reported parameter is an ExactRoot x + s·sqrt(r) (sphere roots irrational in
// general, box slab distances rational), so compare(), within(), to_double() and ulp_error() apply
// as they are. The semantics are exactly those of lib/include/rayproof/csg/ (tree.hpp,
// primitive_spans.hpp, combine.hpp, span.hpp, intersect.hpp), evaluated on exact values:
//
//   ray       RayInput of planar_oracle.hpp: invalid (expected: miss) for a NaN anywhere, an
//             infinite origin or direction component, a zero direction, !(t_min < t_max);
//             t_min' = max(t_min, -maxT), t_max' = min(t_max, maxT), maxT = FLT_MAX (float32)
//             or DBL_MAX (float64).
//   tree      flat nodes, children before parents: invalid (expected: miss) when there is no
//             node, root >= node count, a leaf's primitive index is out of range, an inner
//             node's op is not union/intersection/difference, a child index is not below its
//             parent's, or the depth exceeds csg_max_depth = 64 (a leaf has depth 1). Every node
//             is checked, reachable from the root or not (as rayproof::is_valid(CsgTree)).
//   sphere    span [(b - sqrt(D))/a, (b + sqrt(D))/a] of the whole line, a = d·d, b = d·(c - e),
//             cc = |c - e|² - R², D = b² - a·cc (Gmpq); D <= 0 (miss or tangent line): no span;
//             an invalid sphere (non-finite centre or radius, radius <= 0 incl. -0): no span.
//   box       slab distances (lo_k - e_k)/d_k, (hi_k - e_k)/d_k (rationals) for d_k != 0; an axis
//             with d_k = ±0 constrains nothing when lo_k <= e_k <= hi_k and empties the span
//             otherwise; entry = max of the nears, exit = min of the fars; a span iff
//             entry < exit (a line touching the box in one point or along nothing: no span); an
//             empty box (lo_k > hi_k or NaN) or a non-finite bound: no span.
//   quadric,  the exact quadratic f(t) = a t² + 2 b t + c of quadric_oracle.hpp (ray_quadratic;
//   cylinder, positive multiples of the library's f, so "inside is f < 0" is kept), D = b² - a c:
//   ellipsoid a != 0, D > 0: roots x ∓ sqrt(r) (x = -b/a, r = D/a²); a > 0: [lo, hi]; a < 0:
//             (-inf, lo] and [hi, +inf). D = 0: a > 0 nothing (tangent), a < 0 the whole line
//             (regularised). D < 0: the whole line iff a < 0. a = 0: b != 0 a half-line at
//             -c/(2b) ((-inf, root] for b > 0, [root, +inf) for b < 0); b = 0: the whole line iff
//             c < 0. Infinite ends are flagged (CsgSpanEnd::infinity), never surfaces. A FINITE
//             cylinder (an open tube, not a solid) gives no span; an invalid shape (the rules of
//             quadric_oracle.hpp) gives no span. The library's range limits (an overflowed
//             discriminant or coefficient) are not reproduced: those are the library's misses.
//   torus     not a leaf kind here: the certified torus roots (torus_oracle.hpp) compare exactly
//             with rationals and quadratic irrationals but not with roots of another quartic
//             (two overlapping enclosures of different tori cannot be ordered or proven equal
//             without a resultant), so a coincident-surface tie between two tori could not be
//             decided exactly. Torus leaves are judged by the fuzz target and the unit tests.
//   sweep     combine() of combine.hpp on exact ends: the smallest pending end t (exact
//             comparison), every end at exactly t applied to both operands before the result's
//             state is evaluated (regularised: touching spans merge, zero-length results vanish);
//             where the result changes state the new end comes from the left operand if it
//             changed state at t, else from the right (coincident surfaces: the left one wins).
//             An inner node whose left operand has no span is empty for intersection and
//             difference (Roth's pruning; it changes no result).
//   hit       the first span end e (in order: in, out, in, out, ...) with t_min' < e <= t_max':
//             an entry, or the exit of the span holding t_min'. Its primitive is the index in
//             `primitives` of the leaf that produced that end.
//
// Floating-point environment: every entry point runs its interval filters in its own SSE mode
// (upward rounding, gradual underflow) and its exact parts in round-to-nearest, and restores the
// caller's control register. Functions are reentrant.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "planar_oracle.hpp"
#include "quadric_oracle.hpp"
#include "sphere_oracle.hpp"

namespace rayproof::oracle {

/// The set operations (values as rayproof::CsgOp; any other value of the underlying type is an
/// invalid operation).
enum class CsgOperation : unsigned char { union_ = 0, intersection = 1, difference = 2 };

/// The leaf solids.
enum class CsgPrimitiveKind : unsigned char { sphere, box, quadric, cylinder, ellipsoid };

/// One leaf solid: a sphere (center, radius), a closed box [lo, hi], a quadric solid f < 0, a
/// cylinder (infinite: a solid; finite: no span) or an ellipsoid; the other kinds' fields are
/// ignored. Every value is used exactly as the double given.
struct CsgPrimitiveInput {
    CsgPrimitiveKind kind = CsgPrimitiveKind::sphere;
    double center[3] = {0, 0, 0};
    double radius = 0;
    double lo[3] = {0, 0, 0};
    double hi[3] = {0, 0, 0};
    QuadricInput quadric{};
    CylinderInput cylinder{};
    EllipsoidInput ellipsoid{};
};

/// The sphere |p - center| = radius as a leaf.
CsgPrimitiveInput csg_sphere(const Point3& center, double radius);
/// The closed box [lo, hi] as a leaf.
CsgPrimitiveInput csg_box(const Point3& lo, const Point3& hi);
/// The quadric solid f < 0 as a leaf (possibly unbounded).
CsgPrimitiveInput csg_quadric(const QuadricInput& q);
/// The cylinder as a leaf (finite: never a span).
CsgPrimitiveInput csg_cylinder(const CylinderInput& c);
/// The solid ellipsoid as a leaf.
CsgPrimitiveInput csg_ellipsoid(const EllipsoidInput& e);

/// A node: a leaf (a = primitive index; op and b ignored) or `a op b` of two child nodes.
struct CsgNodeInput {
    bool leaf = true;
    CsgOperation op = CsgOperation::union_;
    std::uint32_t a = 0, b = 0;
};

/// Depth limit of a valid tree (a leaf has depth 1), as rayproof::csg_max_depth.
inline constexpr int csg_max_depth = 64;

/// A CSG tree as rayproof::CsgTree stores it: primitives, flat nodes, the root's node index.
struct CsgInput {
    std::vector<CsgPrimitiveInput> primitives;
    std::vector<CsgNodeInput> nodes;
    std::uint32_t root = 0;

    /// A leaf holding a new primitive; returns its node index and makes it the root.
    std::uint32_t add_leaf(const CsgPrimitiveInput& p);
    /// `a op b`; returns its node index and makes it the root.
    std::uint32_t add_operation(CsgOperation op, std::uint32_t a, std::uint32_t b);
};

/// One exact span end: the ray parameter and the primitive (index in CsgInput::primitives).
/// infinity = -1 / +1: the end is -inf / +inf (an unbounded quadric; t is then unused, 0) — below
/// / above every finite end, equal to an infinite end of the same sign; never a surface.
struct CsgSpanEnd {
    ExactRoot t;
    std::uint32_t primitive = 0;
    int infinity = 0;
};

/// Exact three-way comparison of two span ends (infinite ends included).
int compare(const CsgSpanEnd& a, const CsgSpanEnd& b);

/// The closed parameter interval [in.t, out.t] of the ray's line inside a solid.
struct CsgSpan {
    CsgSpanEnd in, out;
};

/// Exact answer class: invalid input (ray or tree; expected: miss), valid miss, or hit.
enum class CsgVerdict { invalid, miss, hit };

/// Marker for "no primitive".
inline constexpr std::uint32_t csg_no_primitive = std::numeric_limits<std::uint32_t>::max();

/// The exact answer for one ray and tree.
struct CsgAnswer {
    CsgVerdict verdict = CsgVerdict::invalid;
    bool ray_valid = false;   ///< the ray is valid (rule "ray")
    bool tree_valid = false;  ///< the tree is valid (rule "tree")
    ExactRoot t;              ///< exact parameter of the first surface in (t_min', t_max'] (hits)
    std::uint32_t primitive = csg_no_primitive; ///< the primitive that produced it (hits)
    bool entering = false;    ///< the reported end is a span entry (else the exit of the span
                              ///< holding t_min') (hits)
    std::vector<CsgSpan> spans; ///< the exact span list of the whole line (valid ray and tree)
};

/// Exact validity of the tree (rule "tree"). Primitive validity plays no part.
bool is_valid(const CsgInput& tree);

/// True iff the spans are sorted and separated exactly: in < out within each span, out of one <
/// in of the next (the SpanList invariant of span.hpp).
bool is_well_formed(const std::vector<CsgSpan>& spans);

/// The exact span of the whole line inside one primitive (rules "sphere", "box"), at most one,
/// both ends tagged `primitive`. Empty for an invalid ray (no precision check).
std::vector<CsgSpan> primitive_spans(const RayInput& ray, const CsgPrimitiveInput& p, std::uint32_t primitive);

/// The exact sweep (rule "sweep") of two well-formed span lists (precondition; checked with
/// is_well_formed, std::invalid_argument otherwise); the result is well-formed. Throws
/// std::invalid_argument for an operation out of range.
std::vector<CsgSpan> combine_spans(const std::vector<CsgSpan>& a, const std::vector<CsgSpan>& b, CsgOperation op);

/// The exact answer (rules above): verdict, first surface and its primitive, the whole span list.
/// Exact: sphere misses are filtered with interval enclosures of D (exact Gmpq D otherwise), the
/// roots and slab distances are exact ExactRoots, every comparison is compare(ExactRoot, ...).
/// Every node is evaluated at most once (shared subtrees are memoised). Throws
/// std::invalid_argument for a float32 case whose finite ray or primitive values are not floats.
CsgAnswer solve_csg(const RayInput& ray, const CsgInput& tree, Precision precision);

} // namespace rayproof::oracle
