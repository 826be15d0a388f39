// rayproof/torus/quartic.hpp — the quartic F(e + t d) = Σ c_i t^i of a ray and a torus: the
// expanded world form (naive) and the local form in the torus frame with error bounds.
#pragma once

#include <array>
#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/detail/float_bounds.hpp"
#include "rayproof/torus/implicit.hpp"
#include "rayproof/torus/torus.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// Coefficients c[i] of t^i and absolute error bounds err[i] (zero when not derived).
template <class T>
struct TorusQuartic {
    std::array<T, 5> c{};
    std::array<T, 5> err{};
};

// ---- The ray–torus quartic (J. M. Cychosz, "Intersecting a Ray with an Elliptical Torus",
// Graphics Gems II, 1991, for the circular case): with |q(t)|² = α t² + 2β t + |q0|², k = |q0|² + R² - r² and the
// radial part ρ²(t) = aρ t² + 2bρ t + cρ,
//     F(t) = (α t² + 2β t + k)² - 4R² ρ²(t)
//          = α² t⁴ + 4αβ t³ + (2αk + 4β² - 4R² aρ) t² + (4βk - 8R² bρ) t + (k² - 4R² cρ). ---------
/// The naive form: q0 = e - centre, d as given (not normalised), axis a as given, the projection
/// onto the axis through (·a)²/(a·a): aρ = d·d - (d·a)²/(a·a), bρ = q0·d - (q0·a)(d·a)/(a·a),
/// cρ = q0·q0 - (q0·a)²/(a·a). All in T, no error bounds. Cancels: k² - 4R² cρ ~ |q0|⁴ for a far
/// origin (F(e) is formed from terms ~ |q0|⁴ and the roots' information sits in ~ R³ r), and the
/// projections cancel for rays nearly parallel to the axis.
template <class T>
RAYPROOF_INLINE TorusQuartic<T> world_quartic(const Vec3<T>& e, const Vec3<T>& d, const Torus<T>& torus) noexcept
{
    const Vec3<T> q0 = e - torus.center;
    const Vec3<T>& a = torus.axis;
    const T R = torus.major, r = torus.minor;
    const T aa = glm::dot(a, a), da = glm::dot(d, a), qa = glm::dot(q0, a);
    const T alpha = glm::dot(d, d), beta = glm::dot(q0, d), qq = glm::dot(q0, q0);
    const T k = qq + R * R - r * r;
    const T a_rho = alpha - da * da / aa, b_rho = beta - qa * da / aa, c_rho = qq - qa * qa / aa;
    const T R2 = R * R;
    TorusQuartic<T> out;
    out.c = {k * k - T(4) * R2 * c_rho, T(4) * beta * k - T(8) * R2 * b_rho,
             T(2) * alpha * k + T(4) * beta * beta - T(4) * R2 * a_rho, T(4) * alpha * beta, alpha * alpha};
    return out;
}

/// Rounding-depth count for the local coefficients: no path from the local ray to a coefficient
/// has more than 16 roundings (the deepest, c2 and c1, take about 10), so γ_16 times the
/// magnitude (the same expression with |·| on every term) bounds each rounding error to first order.
inline constexpr int torus_coefficient_depth = 16;

/// The local form: o, d are the ray's origin and direction in the torus frame (axis = z), already
/// shifted and scaled (torus/yuksel.hpp), R, r the scaled radii. Here aρ = dx² + dy², bρ = ox dx +
/// oy dy, cρ = ox² + oy² have no cancellation, k uses R² - r² = (R - r)(R + r), and the constant
/// term c0 = F(o) is evaluated as G1(o)·G2(o) (torus/implicit.hpp: accurate when the origin is
/// near the surface). err[i] are first-order bounds of the rounding in forming c[i] from (o, d, R,
/// r) — not of the rounding that produced (o, d) (that perturbs the ray, see docs/numerics_torus.md).
template <class T>
RAYPROOF_INLINE TorusQuartic<T> local_quartic(const Vec3<T>& o, const Vec3<T>& d, T R, T r) noexcept
{
    const T alpha = glm::dot(d, d);
    const T beta = glm::dot(o, d);
    const T oo = glm::dot(o, o);
    const T k = oo + (R - r) * (R + r);
    const T a_rho = d.x * d.x + d.y * d.y;
    const T b_rho = o.x * d.x + o.y * d.y;
    const T R2 = R * R;
    // c0 = F(o) from the factorised form.
    const TorusFactors<T> f = torus_factors(o, Vec3<T>(0, 0, 1), R, r);
    TorusQuartic<T> out;
    out.c = {f.g1 * f.g2, T(4) * beta * k - T(8) * R2 * b_rho,
             T(2) * alpha * k + T(4) * beta * beta - T(4) * R2 * a_rho, T(4) * alpha * beta, alpha * alpha};
    // First-order error bounds: γ_depth times the magnitudes.
    const T m_beta = std::abs(o.x * d.x) + std::abs(o.y * d.y) + std::abs(o.z * d.z);
    const T m_k = oo + R2 + r * r;
    const T m_brho = std::abs(o.x * d.x) + std::abs(o.y * d.y);
    const T g = gamma<T>(torus_coefficient_depth);
    // G_i = (dist_i - r)(dist_i + r): dist_i carries ~u(ρ + |s_i| + dist_i) from ρ, s_i and hypot.
    const T e_d1 = T(4) * unit_roundoff<T>() * (f.rho + std::abs(f.s1) + f.dist1 + r);
    const T e_d2 = T(4) * unit_roundoff<T>() * (f.rho + std::abs(f.s2) + f.dist2 + r);
    const T e_g1 = e_d1 * (std::abs(f.dist1 - r) + f.dist1 + r + e_d1) + gamma<T>(2) * std::abs(f.g1);
    const T e_g2 = e_d2 * (std::abs(f.dist2 - r) + f.dist2 + r + e_d2) + gamma<T>(2) * std::abs(f.g2);
    out.err = {(e_g1 * std::abs(f.g2) + std::abs(f.g1) * e_g2 + e_g1 * e_g2) * (T(1) + gamma<T>(4)) +
                   gamma<T>(1) * std::abs(out.c[0]),
               g * (T(4) * m_beta * m_k + T(8) * R2 * m_brho),
               g * (T(2) * alpha * m_k + T(4) * m_beta * m_beta + T(4) * R2 * a_rho), g * T(4) * alpha * m_beta,
               g * alpha * alpha};
    return out;
}

} // namespace rayproof::detail
