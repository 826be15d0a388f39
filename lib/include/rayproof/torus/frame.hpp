// rayproof/torus/frame.hpp — the torus' local frame: unit vectors with their lengths and an
// orthonormal basis around the axis.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayproof/config.hpp"
#include "rayproof/vec.hpp"

namespace rayproof::detail {

/// v = length · unit, without over- or underflow for any finite v.
template <class T>
struct UnitAndLength {
    Vec3<T> unit{};
    T length = T(0); ///< 0 for a zero or non-finite v (unit is then zero)
};

/// The direction and length of v, scaled by the power of two 2^-ilogb(max|v_i|) first (exact up
/// to components 2^p below the largest, which only lose digits that do not count): unit is unit
/// within a few ULP, length = 2^k |w| within ~1.5 ULP. unit·length reproduces v to ~2u relative.
template <class T>
RAYPROOF_INLINE UnitAndLength<T> unit_and_length(const Vec3<T>& v) noexcept
{
    const T m = std::max(std::max(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
    if (!(m > T(0) && m <= std::numeric_limits<T>::max())) return {};
    const int k = std::ilogb(m);
    const Vec3<T> w(std::ldexp(v.x, -k), std::ldexp(v.y, -k), std::ldexp(v.z, -k)); // max |w_i| in [1, 2)
    const T lw = std::sqrt(glm::dot(w, w));
    return {w / lw, std::ldexp(lw, k)};
}

/// A right-handed orthonormal basis (b1, b2, n) around the unit vector n.
template <class T>
struct Frame {
    Vec3<T> b1{}, b2{}, n{};

    /// Coordinates of v in the frame: (v·b1, v·b2, v·n).
    Vec3<T> to_local(const Vec3<T>& v) const noexcept { return Vec3<T>(glm::dot(v, b1), glm::dot(v, b2), glm::dot(v, n)); }
    /// The world vector with local coordinates l.
    Vec3<T> to_world(const Vec3<T>& l) const noexcept { return l.x * b1 + l.y * b2 + l.z * n; }
};

// ---- T. Duff, J. Burgess, P. Christensen, C. Hery, A. Kensler, M. Liani, R. Villemin, "Building
// an Orthonormal Basis, Revisited", JCGT 6(1), 2017 (Listing 3: branch-free in the sign of n_z) ---
/// The frame around a unit n. Rounding: b1, b2 are formed with a handful of operations each, so
/// (b1, b2, n) is orthonormal to within a few u (Duff et al. measure errors of order 1e-7 in
/// float, i.e. a few ULP); coordinates in it are exact coordinates of the input rotated by a
/// rotation within a few u of orthogonal — a relative perturbation of a few u of each vector.
template <class T>
RAYPROOF_INLINE Frame<T> frame_around(const Vec3<T>& n) noexcept
{
    const T sign = std::copysign(T(1), n.z);
    const T a = T(-1) / (sign + n.z);
    const T b = n.x * n.y * a;
    Frame<T> f;
    f.b1 = Vec3<T>(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
    f.b2 = Vec3<T>(b, sign + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}

} // namespace rayproof::detail
