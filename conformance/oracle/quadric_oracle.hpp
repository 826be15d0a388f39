// conformance/oracle/quadric_oracle.hpp — the exact oracle for ray–quadric queries (issue 4):
// the general quadric, cylinders (infinite and finite), NFF truncated cones, axis-aligned
// ellipsoids.
//
// Independent of lib/, in the style of sphere_oracle.hpp and planar_oracle.hpp: every decision
// is exact (CGAL::Interval_nt filters under a controlled SSE rounding mode, falling back to
// CGAL::Gmpq when an interval does not decide), every reported parameter is an ExactRoot
// x + s·sqrt(r) with rational x, r, so compare(), within(), to_double(), to_float() and
// ulp_error() from sphere_oracle.hpp apply as they are.
//
// Semantics (context.md "Curved shapes (issue 4) — normative definitions"):
//   ray       RayInput of planar_oracle.hpp: p(t) = e + t·d, hits only for t in (t_min', t_max'],
//             t_min' = max(t_min, -maxT), t_max' = min(t_max, maxT), maxT = FLT_MAX (float32)
//             or DBL_MAX (float64). Invalid (expected answer: miss): NaN anywhere, an infinite
//             origin or direction component, a zero direction, !(t_min < t_max).
//   values    every input is used exactly as the double given (float values widened exactly);
//             for a float32 case the finite values must be floats (std::invalid_argument).
//   f         along the ray every shape is one real quadratic f(t) = A t² + 2 B t + C built
//             EXACTLY from the definition (rationals; multiplied through by positive factors
//             only, so sign(f) keeps "inside is f < 0"):
//               quadric    A = dᵀQd, B = dᵀ(Qe + b), C = f(e)
//               cylinder   q = e + t d - base, a = axis:  f = |q × a|² - r²(a·a)
//                          (= (a·a)·(dist² - r²); Lagrange: |q×a|² = |q|²(a·a) - (q·a)²)
//               cone       a = apex - base, Δ = apex_radius - base_radius, q as above:
//                          f = (a·a)|q × a|² - (base_radius (a·a) + Δ (q·a))²
//                          (= (a·a)²·(dist² - (rb + sΔ)²), s = q·a/(a·a))
//               ellipsoid  f = Σ_i w_i (e_i + t d_i - c_i)² - r0² r1² r2²,  w_i = Π_{j≠i} r_j²
//   extent    finite cylinders and cones: additionally 0 <= s <= 1 with s·(a·a) = q·a, i.e.
//             0 <= α + β t <= γ (α = (e - base)·a, β = d·a, γ = a·a), decided exactly at the
//             algebraic root (closed: s = 0 and s = 1 belong to the surface). The cone's f = 0
//             is the double cone; on 0 <= s <= 1 (radii >= 0) it is exactly the NFF cone.
//   hit       the first root of f in (t_min', t_max'] whose point satisfies the extent; a
//             double root (tangent ray, B² = AC) counts; A = 0 (ray parallel to a cylinder's
//             axis, to a cone's generator, along a paraboloid's axis, ...) leaves the linear
//             root -C/(2B); f ≡ 0 along the line (A = B = C = 0: the line lies in the surface)
//             is a MISS, flagged in_surface (like the edge-on triangle: no isolated first point).
//   invalid   ray rules above, and per shape: a non-finite value; quadric: Q = 0 and b = 0 (f
//             constant: no surface or all of space); cylinder: axis = 0, radius <= 0 (incl.
//             -0); cone: apex == base exactly (zero axis), a radius < 0, both radii 0;
//             ellipsoid: a radius <= 0.
//
// Floating-point environment: each entry point runs its interval filters in its own SSE mode
// (upward rounding, gradual underflow) and its exact parts in round-to-nearest, and restores the
// caller's control register: the caller's rounding mode and FTZ/DAZ change no result. Reentrant.
#pragma once

#include <CGAL/Gmpq.h>

#include "planar_oracle.hpp"
#include "sphere_oracle.hpp"

namespace rayproof::oracle {

/// Exact answer class of a curved-shape query: invalid input (expected: miss), miss, hit.
enum class CurvedVerdict { invalid, miss, hit };

/// f(p) = qxx x² + qyy y² + qzz z² + 2 qxy xy + 2 qxz xz + 2 qyz yz + 2 b·p + c.
struct QuadricInput {
    double qxx, qyy, qzz, qxy, qxz, qyz;
    double b[3];
    double c;
};

/// Points at distance `radius` from the line base + s·axis; finite: 0 <= s <= 1 (open, no caps).
struct CylinderInput {
    double base[3];
    double axis[3];
    double radius;
    bool finite;
};

/// NFF truncated cone (open, no caps): axis a = apex - base, s in [0, 1], distance from the axis
/// line = base_radius + s·(apex_radius - base_radius).
struct ConeInput {
    double base[3];
    double base_radius;
    double apex[3];
    double apex_radius;
};

/// Axis-aligned ellipsoid Σ ((p_i - c_i)/r_i)² = 1.
struct EllipsoidInput {
    double center[3];
    double radii[3];
};

/// The exact quadratic of one valid case: f(e + t d) = a t² + 2 b t + c and, when has_extent,
/// the extent condition 0 <= alpha + beta·t <= gamma (gamma > 0).
struct RayQuadratic {
    CGAL::Gmpq a, b, c;
    bool has_extent = false;
    CGAL::Gmpq alpha, beta, gamma;
};

/// Exact answer of one ray–quadric case. t, root_index, tangent and slope are meaningful for
/// hits only.
struct QuadricAnswer {
    CurvedVerdict verdict = CurvedVerdict::invalid;
    ExactRoot t;             ///< the exact first root in (t_min', t_max'] inside the extent
    int root_index = -1;     ///< 0: the smaller real root of f, 1: the larger (a linear f: 0)
    bool tangent = false;    ///< a double root (A != 0, B² = AC): f touches 0 without crossing
    int slope = 0;           ///< sign of df/dt at the root: -1 entering f < 0, +1 leaving, 0 tangent
    bool in_surface = false; ///< A = B = C = 0 exactly: the whole line lies in f = 0 (a miss)
};

/// Exact validity (rules "ray" and "invalid" above). No precision check.
bool is_valid(const QuadricInput& q);
bool is_valid(const CylinderInput& c);
bool is_valid(const ConeInput& c);
bool is_valid(const EllipsoidInput& e);

/// The exact quadratic (rationals, no rounding) of a valid ray and shape; the ray's t range and
/// the validity rules play no part (precondition: finite values; otherwise
/// std::invalid_argument).
RayQuadratic ray_quadratic(const RayInput& ray, const QuadricInput& q);
RayQuadratic ray_quadratic(const RayInput& ray, const CylinderInput& c);
RayQuadratic ray_quadratic(const RayInput& ray, const ConeInput& c);
RayQuadratic ray_quadratic(const RayInput& ray, const EllipsoidInput& e);

/// The exact verdict. Exact: the sign of A, the sign of B² - AC, the position of each root
/// against t_min', t_max' and the extent come from Interval_nt enclosures (A, B, C and α, β, γ in
/// the forms above; roots with the cancellation-free Press form intersected with the textbook
/// one) when they decide, and from the Gmpq quadratic otherwise (A = 0, tangency, roots within
/// rounding of t_min'/t_max' or of s = 0 / s = 1, over- and underflow). Throws
/// std::invalid_argument for a float32 case whose finite values are not floats.
CurvedVerdict classify_quadric(const RayInput& ray, const QuadricInput& q, Precision precision);
CurvedVerdict classify_cylinder(const RayInput& ray, const CylinderInput& c, Precision precision);
CurvedVerdict classify_cone(const RayInput& ray, const ConeInput& c, Precision precision);
CurvedVerdict classify_ellipsoid(const RayInput& ray, const EllipsoidInput& e, Precision precision);

/// As classify_*, plus the exact first root: (-B ∓ sqrt(B² - AC))/A written as the ExactRoot
/// x ∓ sqrt(r), x = -B/A, r = (B² - AC)/A² (ascending regardless of the sign of A), or -C/(2B)
/// when A = 0; a perfect-square r gives a rational root. The extent test at an irrational root
/// is the exact sign of (α + βx - bound) ± β·sqrt(r).
QuadricAnswer solve_quadric(const RayInput& ray, const QuadricInput& q, Precision precision);
QuadricAnswer solve_cylinder(const RayInput& ray, const CylinderInput& c, Precision precision);
QuadricAnswer solve_cone(const RayInput& ray, const ConeInput& c, Precision precision);
QuadricAnswer solve_ellipsoid(const RayInput& ray, const EllipsoidInput& e, Precision precision);

} // namespace rayproof::oracle
