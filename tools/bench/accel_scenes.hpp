// tools/bench/accel_scenes.hpp — the two scenes of rayproof-bench-accel: the SPD sphereflake as
// spheres, and the same flake with every sphere replaced by an 80-triangle icosphere (one mesh).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <rayproof/camera.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>
#include <rayproof/scene/icosphere.hpp>
#include <rayproof/scene/sphereflake.hpp>
#include <rayproof/sphere/sphere.hpp>

namespace rayproof::bench {

/// Subdivision level of the icosphere standing in for each flake sphere: 20·4^1 = 80 triangles.
inline constexpr int kFlakeIcosphereLevel = 1;

/// The benchmark's scenes, both float (Embree's precision): the flake (SPD balls.c at the given
/// size factor; level 4 = 7381 spheres), its spheres, the same flake as one triangle mesh
/// (make_icosphere(1, centre, radius) per sphere, vertices not shared between spheres: level 4 =
/// 590 480 triangles), and the SPD lights and view (no floor: the scenes are the flake alone).
struct AccelScenes {
    SphereFlake<float> flake;
    TriangleMesh<float> mesh;
    std::vector<std::uint32_t> triangle_sphere; // triangle -> the sphere it tessellates
};

/// Builds both scenes. Throws std::invalid_argument for a size factor outside 0..6 (as
/// make_sphereflake) and std::length_error if the mesh would need more than 2^32 - 1 vertices.
inline AccelScenes make_accel_scenes(int flake_level)
{
    AccelScenes s;
    s.flake = make_sphereflake<float>(flake_level);
    const std::size_t n = s.flake.spheres.size();
    const std::size_t nv = icosphere_vertex_count(kFlakeIcosphereLevel);
    const std::size_t nt = icosphere_triangle_count(kFlakeIcosphereLevel);
    if (n * nv >= std::size_t(0xFFFFFFFFu)) throw std::length_error("flake mesh too large for 32-bit indices");
    s.mesh.vertices.reserve(n * nv);
    s.mesh.triangles.reserve(n * nt);
    s.triangle_sphere.reserve(n * nt);
    for (std::size_t i = 0; i < n; ++i) {
        const Sphere<float>& sp = s.flake.spheres[i];
        const TriangleMesh<float> ico = make_icosphere<float>(kFlakeIcosphereLevel, sp.center, sp.radius);
        const auto base = static_cast<std::uint32_t>(s.mesh.vertices.size());
        s.mesh.vertices.insert(s.mesh.vertices.end(), ico.vertices.begin(), ico.vertices.end());
        for (const auto& t : ico.triangles) {
            s.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
            s.triangle_sphere.push_back(static_cast<std::uint32_t>(i));
        }
    }
    return s;
}

} // namespace rayproof::bench
