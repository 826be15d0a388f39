// rayproof/polyhedron/lecture.hpp — the lecture's ray–polyhedron procedure: bounding sphere,
// front faces, plane hits, inside–outside test, smallest t.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "rayproof/bounding_sphere.hpp" // may_intersect
#include "rayproof/config.hpp"
#include "rayproof/detail/planar_exact.hpp"
#include "rayproof/detail/planar_normal.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/polygon/certified.hpp"
#include "rayproof/polyhedron/polyhedron.hpp"

namespace rayproof {

namespace detail {

/// Whether hit `a` (on plane pa) has an exactly smaller t than hit `b` (on plane pb). With proven
/// enclosures on both (finite t_error), disjoint enclosures decide; overlapping ones are compared
/// exactly (compare_plane_parameters: the sign of N_a M_b - N_b M_a). Without proofs, the
/// computed t are compared. Ties are not "before" (the lower face index wins).
template <class T>
inline bool hit_before(const Ray<T>& ray, const Hit<T>& a, const Plane<T>& pa, const Hit<T>& b,
                       const Plane<T>& pb) noexcept
{
    constexpr T big = std::numeric_limits<T>::max();
    if (!(a.t_error <= big && b.t_error <= big)) return a.t < b.t;
    // Enclosure ends rounded outward (sums in double, one rounding each, then a step).
    const double a_hi = next_up(double(a.t) + double(a.t_error)), a_lo = next_down(double(a.t) - double(a.t_error));
    const double b_hi = next_up(double(b.t) + double(b.t_error)), b_lo = next_down(double(b.t) - double(b.t_error));
    if (a_hi < b_lo) return true;
    if (b_hi <= a_lo) return false;
    try {
        const Ray<T> r = materialize(ray);
        ExactPlane xa = ExactPlane::of(r, materialize(pa)), xb = ExactPlane::of(r, materialize(pb));
        return compare_plane_parameters(xa, xb) < 0;
    } catch (...) { // std::bad_alloc in ExactFloat: keep the earlier face
        return false;
    }
}

} // namespace detail

namespace polyhedron_method {

/// lecture — the lecture's procedure for a polyhedron (Purgathofer, Ray Tracing, the
/// ray–polyhedron slide):
///   1. "use bounding sphere to eliminate easy cases": rayproof::may_intersect(ray, bound),
///      which has no false misses (skipped when the bound is invalid);
///   2. "locate front faces d·n < 0" (faces = Faces::front, the default; Faces::both also
///      reports back faces, i.e. exit hits);
///   3. "solve plane equation" and 4. "perform inside–outside test": the polygon method
///      `polygon`, its own Faces and Edges options replaced by this method's `faces` and `edges`
///      (default Edges::closed: every face contains its edges and vertices);
///   5. "smallest t to inside point is first intersection point": the face with the smallest t;
///      Hit::primitive = its index in `faces`.
/// For a closed B-rep with outward normals the front faces are exactly the entry faces, so a ray
/// starting inside the solid sees no front face ahead of it (convex solid) and misses with
/// Faces::front, as the lecture's procedure implies; Faces::both then reports the exit face.
/// Why closed faces: the half-open rule is crack-free only among polygons sharing one plane (one
/// projection). Faces of a B-rep meet at an angle, each projected along its own dominant axis, so
/// a point of a shared edge can fall on the excluded boundary of both faces (the cube [0,1]^3: a
/// ray from (2, 2, 0.5) toward the edge x = y = 1 would miss). Closed faces report such a ray on
/// every incident face at the same t; the lowest index wins.
///
/// Numerics contract: that of the polygon method for each face. With a certified polygon method
/// (proven t_error), the winning face is the one with the exactly smallest t (overlapping
/// enclosures are ordered exactly), ties to the lowest face index; so the classification and the
/// winner are exact, and t, t_error are those of the winning face's certified hit.
/// Certified faces with Edges::closed are watertight: a ray whose exact segment (t_min, t_max]
/// enters the solid through its boundary (edges and vertices included) hits — for a B-rep whose
/// exact face regions (each face's rounded plane and projected vertices, polygon.hpp) close up,
/// e.g. one whose vertices lie exactly on their faces' planes; a ray touching the boundary
/// without entering (grazing an edge or vertex) may hit too. With a floating-point polygon method
/// nothing is claimed (computed t compared, ties to the lowest index; rays through edges and
/// vertices miss often, measured in test_polyhedron.cpp). The bounding-sphere step never loses a
/// hit (its own contract). Hit::normal = the unit normal of the winning face's plane as given
/// (outward for a correctly oriented B-rep; for an exit hit under Faces::both it points along
/// the ray). u, v = NaN.
/// Inputs: invalid ray: miss; invalid faces are never hit; no faces: miss.
template <class PolygonMethod = polygon_method::Certified>
struct Lecture {
    static constexpr const char* name = "lecture";
    Faces faces = Faces::front;
    PolygonMethod polygon{};
    Edges edges = Edges::closed;

    template <class T>
    std::optional<Hit<T>> intersect(const Ray<T>& ray, const Polyhedron<T>& p) const noexcept
    {
        if (!may_hit(ray, p)) return std::nullopt;
        const PolygonMethod m = face_method();
        std::optional<Hit<T>> best;
        std::uint32_t best_face = 0;
        for (std::uint32_t i = 0; i < p.faces.size(); ++i) {
            const std::optional<Hit<T>> h = m.intersect(ray, p.faces[i]);
            if (!h) continue;
            if (!best || detail::hit_before(ray, *h, p.faces[i].plane, *best, p.faces[best_face].plane)) {
                best = h;
                best_face = i;
            }
        }
        if (best) {
            best->primitive = best_face;
            best->normal = detail::plane_unit_normal(p.faces[best_face].plane);
        }
        return best;
    }

    template <class T>
    bool occluded(const Ray<T>& ray, const Polyhedron<T>& p) const noexcept
    {
        if (!may_hit(ray, p)) return false;
        const PolygonMethod m = face_method();
        for (const Polygon<T>& f : p.faces)
            if (m.occluded(ray, f)) return true;
        return false;
    }

private:
    PolygonMethod face_method() const noexcept
    {
        PolygonMethod m = polygon;
        m.faces = faces;
        m.edges = edges;
        return m;
    }

    // Step 1: the bounding sphere (no false misses); an invalid bound disables the step.
    template <class T>
    static bool may_hit(const Ray<T>& ray, const Polyhedron<T>& p) noexcept
    {
        if (!is_valid(ray) || p.faces.empty()) return false;
        return !is_valid(p.bound) || may_intersect(ray, p.bound);
    }
};

} // namespace polyhedron_method

} // namespace rayproof
