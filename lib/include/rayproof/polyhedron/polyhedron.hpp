// rayproof/polyhedron/polyhedron.hpp — a polyhedron as a boundary representation (B-rep): its
// polygonal faces and a bounding sphere.
#pragma once

#include <utility>
#include <vector>

#include "rayproof/polygon/polygon.hpp"
#include "rayproof/polyhedron/bounding_sphere.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// A polyhedron given by its faces (a B-rep), each a Polygon with its own plane, and a ball
/// `bound` containing every face (the lecture's "use bounding sphere to eliminate easy cases").
/// For a closed B-rep, the face normals should point outward (make_polygon: vertices
/// counter-clockwise seen from outside); then the front faces of a ray (d·n < 0) are exactly the
/// faces where it enters the solid.
/// `bound` must contain the exact region of every face, or hits outside it are lost; an invalid
/// bound (radius <= 0, NaN or +inf) disables the early-out instead.
template <class T>
struct Polyhedron {
    std::vector<Polygon<T>> faces;
    Sphere<T> bound;
};

/// The polyhedron with these faces and the conservative bound
/// bounding_sphere(faces) (polyhedron/bounding_sphere.hpp).
template <class T>
inline Polyhedron<T> make_polyhedron(std::vector<Polygon<T>> faces)
{
    const Sphere<T> bound = bounding_sphere(faces);
    return Polyhedron<T>{std::move(faces), bound};
}

} // namespace rayproof
