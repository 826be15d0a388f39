// rayproof/torus/implicit.hpp — the torus' defining quartic in factorised form: values and
// gradient without the cancellation of the expanded quartic.
#pragma once

#include <cmath>

#include "rayproof/config.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// The defining function of the torus at q = p - centre (unit axis n, radii R, r), through the
/// identity (|q|² + R² - r²)² - 4R²ρ² = G1·G2 with
///     G1 = (ρ - R)² + h² - r²,   G2 = (ρ + R)² + h² - r²,   h = q·n,  ρ = |q - h n|
/// (|q|² = ρ² + h², and K² - (2Rρ)² = (K - 2Rρ)(K + 2Rρ)). G1 is the squared distance to the core
/// circle minus r², G2 the same for the circle mirrored through the axis; each is evaluated as
/// (dist - r)(dist + r) with dist = hypot(ρ ∓ R, h), so near the surface the value carries an
/// error of order u·(|q| + R)·dist instead of the expanded quartic's u·(|q|² + R²)².
template <class W>
struct TorusFactors {
    Vec3<W> radial{}; ///< (q - h n)/ρ, the unit radial direction (zero on the axis)
    W rho{};          ///< ρ, distance from the axis
    W h{};            ///< signed height along the axis
    W s1{}, s2{};     ///< ρ - R, ρ + R
    W dist1{}, dist2{}; ///< hypot(s1, h), hypot(s2, h)
    W g1{}, g2{};     ///< G1, G2 (F = G1·G2)
};

template <class W>
RAYPROOF_INLINE TorusFactors<W> torus_factors(const Vec3<W>& q, const Vec3<W>& n, W R, W r) noexcept
{
    TorusFactors<W> f;
    f.h = glm::dot(q, n);
    const Vec3<W> qp = q - f.h * n;
    f.rho = std::sqrt(glm::dot(qp, qp));
    f.radial = f.rho > W(0) ? qp / f.rho : Vec3<W>(W(0));
    f.s1 = f.rho - R;
    f.s2 = f.rho + R;
    f.dist1 = std::hypot(f.s1, f.h);
    f.dist2 = std::hypot(f.s2, f.h);
    f.g1 = (f.dist1 - r) * (f.dist1 + r);
    f.g2 = (f.dist2 - r) * (f.dist2 + r);
    return f;
}

/// ∇F = G2 ∇G1 + G1 ∇G2 = 2[(G2 (ρ - R) + G1 (ρ + R)) radial + (G1 + G2) h n], which equals the
/// expanded 4(|q|² + R² - r²) q - 8R² (q - h n) (on the axis the radial coefficient vanishes).
/// Outward: F < 0 inside. On the surface G1 = 0 (or G2 = 0) it is G2 ∇G1 (G1 ∇G2), so the
/// direction is that of ∇G1 (∇G2) times the sign of the other factor — for a ring torus (r < R)
/// G2 > 0 everywhere, and the normal is the unit vector from the core circle to the point.
template <class W>
RAYPROOF_INLINE Vec3<W> torus_gradient(const TorusFactors<W>& f, const Vec3<W>& n) noexcept
{
    return W(2) * ((f.g2 * f.s1 + f.g1 * f.s2) * f.radial + ((f.g1 + f.g2) * f.h) * n);
}

} // namespace rayproof::detail
