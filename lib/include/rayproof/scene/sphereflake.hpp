// rayproof/scene/sphereflake.hpp — Eric Haines' SPD "balls" scene (the sphereflake), the
// embedded default scene.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "rayproof/camera.hpp"
#include "rayproof/sphere/sphere.hpp"

namespace rayproof {

/// The sphereflake of SPD balls.c (Haines, "A Proposal for Standard Graphics Environments",
/// IEEE CG&A 1987): a root sphere of radius 0.5 at the origin whose outward axis is +z; every
/// sphere of radius r carries 9 children of radius r/3, tangent to it (centres at distance 4r/3),
/// arranged about its outward axis — six on the equator every 60° starting at azimuth 15°, three
/// at elevation asin(2/sqrt 6) = 54.7356° at azimuths 45°, 165°, 285° — recursively; a child's
/// outward axis points away from its parent. The frame of a child is the minimal rotation taking
/// +z to its axis (Rodrigues about z × axis), as SPD's lib_create_axis_rotate_matrix does.
///
/// Spheres are stored in depth-first preorder (SPD's output order), so the descendants of sphere
/// i are exactly [i + 1, subtree_end[i]). The geometry is computed in double and rounded to T.
template <class T>
struct SphereFlake {
    std::vector<Sphere<T>> spheres;
    std::vector<std::uint32_t> subtree_end;
    std::vector<std::uint8_t> depth; // 0 for the root
    std::array<Vec3<T>, 4> floor{};  // SPD's floor square, z = -0.5, ±12 in x and y
    std::array<Vec3<T>, 3> lights{}; // (4,3,2), (1,-4,4), (-3,1,5)
    View view;                       // eye (2.1,1.3,1.7), at origin, up +z, 45°, 512x512
};

/// Number of spheres for SPD size factor n: sum_{k=0..n} 9^k (1, 10, 91, 820, 7381, 66430, ...).
constexpr std::size_t sphereflake_count(int size_factor) noexcept
{
    std::size_t n = 0, p = 1;
    for (int k = 0; k <= size_factor; ++k, p *= 9) n += p;
    return n;
}

namespace detail {

struct FlakeFrame {
    Vec3<double> x, y, z; // columns of the rotation taking +z to the axis
};

inline FlakeFrame flake_frame(const Vec3<double>& axis)
{
    // SPD: identity for +z, a half turn about y for -z, else rotate about z × axis by acos(z·axis).
    if (axis.z >= 1.0) return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (axis.z <= -1.0) return {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    const Vec3<double> k = glm::normalize(glm::cross(Vec3<double>(0, 0, 1), axis));
    const double angle = std::acos(axis.z);
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    auto rot = [&](const Vec3<double>& v) { // Rodrigues' rotation formula
        return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * t;
    };
    return {rot({1, 0, 0}), rot({0, 1, 0}), rot({0, 0, 1})};
}

// The nine child directions in the canonical frame (outward axis +z), in SPD's order: three
// sets rotated by 120° about z, each {elevated, equator, equator}.
inline std::array<Vec3<double>, 9> flake_directions()
{
    constexpr double pi = 3.14159265358979323846;
    const double elev = std::asin(2.0 / std::sqrt(6.0));
    std::array<Vec3<double>, 9> dirs{};
    for (int set = 0; set < 3; ++set) {
        const double base = set * 2.0 * pi / 3.0;
        const double az[3] = {base + pi / 4, base + pi / 12, base + 5 * pi / 12};
        const double el[3] = {elev, 0, 0};
        for (int k = 0; k < 3; ++k)
            dirs[set * 3 + k] = {std::cos(el[k]) * std::cos(az[k]), std::cos(el[k]) * std::sin(az[k]),
                                 std::sin(el[k])};
    }
    return dirs;
}

template <class T>
void emit_flake(SphereFlake<T>& f, const std::array<Vec3<double>, 9>& dirs, const Vec3<double>& c,
                double r, const Vec3<double>& axis, int levels_left, int depth)
{
    const auto index = static_cast<std::uint32_t>(f.spheres.size());
    f.spheres.push_back(Sphere<T>{Vec3<T>(c), static_cast<T>(r)});
    f.subtree_end.push_back(0);
    f.depth.push_back(static_cast<std::uint8_t>(depth));
    if (levels_left > 0) {
        const FlakeFrame m = flake_frame(axis);
        const double dist = r * (1.0 + 1.0 / 3.0);
        for (const Vec3<double>& v : dirs) {
            const Vec3<double> child_axis = m.x * v.x + m.y * v.y + m.z * v.z;
            emit_flake(f, dirs, c + dist * child_axis, r / 3.0, child_axis, levels_left - 1, depth + 1);
        }
    }
    f.subtree_end[index] = static_cast<std::uint32_t>(f.spheres.size());
}

} // namespace detail

/// Generate the sphereflake for SPD size factor 0..6 (7381 spheres at 4, 66430 at 5).
/// Throws std::invalid_argument outside that range.
template <class T>
SphereFlake<T> make_sphereflake(int size_factor)
{
    if (size_factor < 0 || size_factor > 6)
        throw std::invalid_argument("sphereflake size factor must be in 0..6");
    SphereFlake<T> f;
    f.spheres.reserve(sphereflake_count(size_factor));
    detail::emit_flake(f, detail::flake_directions(), {0, 0, 0}, 0.5, {0, 0, 1}, size_factor, 0);
    f.floor = {Vec3<T>(12, 12, -0.5), Vec3<T>(-12, 12, -0.5), Vec3<T>(-12, -12, -0.5),
               Vec3<T>(12, -12, -0.5)};
    f.lights = {Vec3<T>(4, 3, 2), Vec3<T>(1, -4, 4), Vec3<T>(-3, 1, 5)};
    f.view.from = {2.1, 1.3, 1.7};
    f.view.at = {0, 0, 0};
    f.view.up = {0, 0, 1};
    f.view.angle_deg = 45;
    f.view.hither = 0.01;
    f.view.width = 512;
    f.view.height = 512;
    return f;
}

} // namespace rayproof
