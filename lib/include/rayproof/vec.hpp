// rayproof/vec.hpp — the GLM vector types rayproof uses.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>
#include <glm/geometric.hpp>

namespace rayproof {

/// 3-vector of scalar T (GLM, default packing).
template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

/// Exact conversion of a vector to a wider scalar (float -> double is exact).
template <class W, class T>
constexpr Vec3<W> widen(const Vec3<T>& v) noexcept
{
    return Vec3<W>(static_cast<W>(v.x), static_cast<W>(v.y), static_cast<W>(v.z));
}

/// Component-wise |v| without branches (glm::abs compiles to data-dependent branches on GCC 12,
/// which mispredict in intersection loops).
template <class T>
inline Vec3<T> abs(const Vec3<T>& v) noexcept
{
    return Vec3<T>(std::fabs(v.x), std::fabs(v.y), std::fabs(v.z));
}

} // namespace rayproof
