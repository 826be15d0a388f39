// rayproof/detail/quadric_expanded.hpp — the "expanded" ray equation of every quadric shape:
// the ray inserted into the surface equation as written, collected in powers of t. Shared by
// quadric_method::naive and quadric_method::press (which differ only in solving it).
#pragma once

#include "rayproof/config.hpp"
#include "rayproof/detail/quadric_axial.hpp"
#include "rayproof/quadric/ellipsoid.hpp"
#include "rayproof/quadric/quadric.hpp"
#include "rayproof/quadric/roots.hpp"
#include "rayproof/ray.hpp"

namespace rayproof::detail {

/// General quadric: A = dᵀQd, B = dᵀ(Qe + b), C = f(e) = e·(Qe) + 2 b·e + c, all in T.
template <class T>
RAYPROOF_INLINE QuadraticCoefficients<T> expanded_coefficients(const Ray<T>& ray, const Quadric<T>& q) noexcept
{
    const Vec3<T>& d = ray.direction;
    const Vec3<T>& e = ray.origin;
    const T a = glm::dot(d, quadric_apply(q, d));
    const T b = glm::dot(d, quadric_apply(q, e) + q.b);
    return {a, b, evaluate(q, e)};
}

/// Ellipsoid: Σ (w_i + t d_i)²/r_i² - 1 with w = e - center and the weights 1/r_i² formed
/// first: A = Σ d_i² /r_i², B = Σ d_i w_i /r_i², C = Σ w_i² /r_i² - 1 (C cancels for origins
/// near the surface and, relative to B², for far origins).
template <class T>
RAYPROOF_INLINE QuadraticCoefficients<T> expanded_coefficients(const Ray<T>& ray, const Ellipsoid<T>& el) noexcept
{
    const Vec3<T>& d = ray.direction;
    const Vec3<T> w = ray.origin - el.center;
    const Vec3<T> inv = Vec3<T>(1) / (el.radii * el.radii);
    return {glm::dot(d * d, inv), glm::dot(d * w, inv), glm::dot(w * w, inv) - T(1)};
}

/// Cylinder: axial_expanded with dr = 0: A = d·d - (d·a)²/(a·a), B = d·w - (d·a)(w·a)/(a·a),
/// C = w·w - (w·a)²/(a·a) - r².
template <class T>
RAYPROOF_INLINE QuadraticCoefficients<T> expanded_coefficients(const Ray<T>& ray, const Cylinder<T>& c) noexcept
{
    return axial_expanded(ray, make_axial(c));
}

/// Cone: axial_expanded (see there).
template <class T>
RAYPROOF_INLINE QuadraticCoefficients<T> expanded_coefficients(const Ray<T>& ray, const Cone<T>& c) noexcept
{
    return axial_expanded(ray, make_axial(c));
}

} // namespace rayproof::detail
