// rayproof/polygon/make_polygon.hpp — a polygon from its vertices: the plane by Newell's method.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "rayproof/config.hpp"
#include "rayproof/polygon/polygon.hpp"

namespace rayproof {

/// The polygon with these vertices (in order) and the plane fitted by Newell's method
/// (Sutherland, Sproull & Schumacker, "A Characterization of Ten Hidden-Surface Algorithms",
/// Computing Surveys 1974): n = Σ (v_i - v_{i+1}) × (v_i + v_{i+1}) / 2 over the closed loop,
/// component-wise n_x = Σ (y_i - y_{i+1})(z_i + z_{i+1}) etc., and D = -n·c with c the centroid
/// of the vertices. n is the area vector of the loop (exact for planar polygons, a least-squares
/// style fit for slightly non-planar ones), oriented by the right-hand rule: counter-clockwise
/// vertices seen from the front give a normal pointing to the viewer — for a B-rep, list each
/// face counter-clockwise seen from outside to get outward normals.
///
/// Numerics contract: computed in double (vertices scaled by a power of two first, so that no
/// product over- or underflows for any finite input), normalised, then rounded to T; D is
/// -n_T·c computed in double from the rounded normal, rounded to T. The result is a plane close
/// to the vertices, not exactly through them: the polygon is *defined* by that rounded plane and
/// the projection of its vertices (see Polygon), so every method and the oracle agree on it.
/// Degenerate input — fewer than 3 vertices, a zero Newell normal (e.g. all vertices equal or
/// collinear with exactly cancelling terms), a non-finite vertex coordinate — gives the invalid
/// plane {normal 0, d 0}: the polygon is never hit.
template <class T>
inline Polygon<T> make_polygon(std::vector<Vec3<T>> vertices)
{
    Polygon<T> p;
    const std::size_t n = vertices.size();
    bool finite = n >= 3;
    double big = 0;
    for (const Vec3<T>& v : vertices) {
        for (int i = 0; i < 3; ++i) {
            finite = finite && detail::is_finite(v[i]);
            big = std::max(big, std::fabs(static_cast<double>(v[i])));
        }
    }
    if (finite && big > 0) {
        // Scale by 2^-e (exact unless a coordinate drops below the normal range: only the
        // direction of the normal is wanted, and this keeps every product finite).
        int e = 0;
        std::frexp(big, &e);
        Vec3<double> nn(0), sum(0);
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3<double> a = widen<double>(vertices[i]), b = widen<double>(vertices[i + 1 == n ? 0 : i + 1]);
            const Vec3<double> sa(std::ldexp(a.x, -e), std::ldexp(a.y, -e), std::ldexp(a.z, -e));
            const Vec3<double> sb(std::ldexp(b.x, -e), std::ldexp(b.y, -e), std::ldexp(b.z, -e));
            nn.x += (sa.y - sb.y) * (sa.z + sb.z);
            nn.y += (sa.z - sb.z) * (sa.x + sb.x);
            nn.z += (sa.x - sb.x) * (sa.y + sb.y);
            sum += sa;
        }
        const double m = std::max(std::max(std::fabs(nn.x), std::fabs(nn.y)), std::fabs(nn.z));
        if (m > 0 && m <= std::numeric_limits<double>::max()) {
            const Vec3<double> w = nn / m;
            const Vec3<double> unit = w / std::sqrt(glm::dot(w, w));
            T nx = static_cast<T>(unit.x), ny = static_cast<T>(unit.y), nz = static_cast<T>(unit.z);
            RAYPROOF_FP_BARRIER(nx); // keep the narrowing: D is computed from the rounded normal
            RAYPROOF_FP_BARRIER(ny); // (GCC 12 -O2 drops double(float(x)) round trips, config.hpp)
            RAYPROOF_FP_BARRIER(nz);
            const Vec3<T> nt(nx, ny, nz);
            // centroid = 2^e · sum / n; D = -n_T · centroid (|n_T| ~ 1, so no overflow beyond
            // the coordinates' own magnitude).
            const Vec3<double> c = (sum / static_cast<double>(n));
            const double d = -std::ldexp(glm::dot(widen<double>(nt), c), e);
            if (std::fabs(d) <= static_cast<double>(std::numeric_limits<T>::max())) // else no finite plane
                p.plane = Plane<T>{nt, static_cast<T>(d)};
        }
    }
    p.vertices = std::move(vertices);
    return p;
}

} // namespace rayproof
