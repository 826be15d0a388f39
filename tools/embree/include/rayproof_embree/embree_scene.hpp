// rayproof_embree/embree_scene.hpp — Intel Embree 3 (Debian's libembree-dev) behind rayproof's
// types, so that the conformance runner and the benchmark measure Embree on exactly the rays and
// primitives they give rayproof (issue 5).
//
// Not library code: lib/ never depends on Embree. The adapter states what Embree does, it
// promises nothing Embree does not: Embree's intersection kernels are plain float arithmetic
// without error bounds, so every answer here is "measured only" (docs/conformance.md,
// "Acceleration structures and Embree").
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <rayproof/hit.hpp>
#include <rayproof/mesh/triangle_mesh.hpp>
#include <rayproof/ray.hpp>
#include <rayproof/sphere/sphere.hpp>

namespace rayproof::embree {

/// Embree's two scene flavours: `fast` is the default scene (RTC_SCENE_FLAG_NONE, build quality
/// RTC_BUILD_QUALITY_MEDIUM); `robust` adds RTC_SCENE_FLAG_ROBUST ("avoid optimizations that
/// reduce arithmetic accuracy", Embree 3 API manual), same build quality.
enum class Mode { fast, robust };

/// The name used in tables and CSV files: "embree_fast" / "embree_robust".
const char* mode_name(Mode mode) noexcept;

/// Thrown for every error Embree reports through rtcGetDeviceError (device creation, buffer
/// allocation, scene commit, queries): the message names the Embree error code, Embree's own
/// text (from the device error callback) and the adapter call that failed.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One committed Embree scene with its own device (so that memory_bytes() and the build time
/// belong to this scene alone). Immutable after construction; intersect/occluded may be called
/// from several threads at once (Embree's rtcIntersect1/rtcOccluded1 on a committed scene are
/// thread-safe). Movable, not copyable; a moved-from Scene may only be destroyed or assigned.
///
/// Semantics (measured, not guaranteed — Embree has no numerics contract):
/// - Geometry: spheres as one RTC_GEOMETRY_TYPE_SPHERE_POINT geometry, one float4 vertex
///   (x, y, z, r) per sphere; meshes as one RTC_GEOMETRY_TYPE_TRIANGLE geometry (float3 vertices,
///   uint3 indices). Embree's primID is the index into the input vector, so Hit::primitive is the
///   same index rayproof's queries report. Invalid primitives (radius <= 0 or NaN, non-finite
///   coordinates) are dropped by Embree's builder and never hit (Embree 3 manual, "invalid
///   primitives"); a triangle index outside the vertex array is rejected here
///   (std::invalid_argument) since Embree would read out of bounds.
/// - Interval: Embree tests t in the CLOSED segment [tnear, tfar]; rayproof's is (t_min, t_max].
///   The adapter passes tnear = t_min, tfar = t_max (+inf stays +inf: Embree accepts an infinite
///   tfar, and every reported t is finite), so a hit at exactly t == t_min is reported by Embree
///   and not by rayproof. Embree requires 0 <= tnear: a ray with t_min < 0 (or one rayproof calls
///   invalid: NaN, infinite origin/direction, zero direction, !(t_min < t_max)) is answered as a
///   miss without calling Embree. ray.mask = 0xFFFFFFFF (Embree is built with ray masks; a mask of
///   0 would skip the geometry), time = 0, flags = 0.
/// - Floating-point environment: every query and the build run under a scoped guard that sets
///   FTZ and DAZ in MXCSR (as Embree's manual asks for performance) and restores the caller's
///   MXCSR afterwards; results are those of Embree with flush-to-zero arithmetic.
/// - Hit: t = tfar after the query; normal = Embree's geometric normal Ng normalised (Ng has
///   rayproof's orientation: triangles (v1-v0)×(v2-v0), spheres outward; checked by the tests); u, v =
///   Embree's barycentrics (weights of v1, v2) for triangles, NaN for spheres; t_error = +inf
///   (Embree proves no bound). Embree's closest-hit tie rule between equal t is its own (not the
///   lowest index).
class Scene {
public:
    /// Builds and commits the scene. `build_threads` = 0 lets Embree use every hardware thread
    /// (its default); n > 0 passes "threads=n" to rtcNewDevice (the single-thread benchmark
    /// uses 1). Throws Error on any Embree error.
    Scene(const std::vector<Sphere<float>>& spheres, Mode mode, unsigned build_threads = 0);
    Scene(const TriangleMesh<float>& mesh, Mode mode, unsigned build_threads = 0);
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    /// Closest hit by rtcIntersect1 (semantics above); nothing for a miss. Per-ray calls do not
    /// poll rtcGetDeviceError (Embree reports errors only for arguments the adapter never passes);
    /// the bulk calls do.
    std::optional<Hit<float>> intersect(const Ray<float>& ray) const;
    /// Any hit by rtcOccluded1 in [tnear, tfar] (semantics above). Embree does not promise
    /// occluded == intersect.has_value(); the conformance runner measures it.
    bool occluded(const Ray<float>& ray) const;

    /// Closest hits of n rays into out[0..n): rtcIntersect1M over chunks (Embree's ray streams,
    /// `coherent` sets RTC_INTERSECT_CONTEXT_FLAG_COHERENT) when `stream`, else an rtcIntersect1
    /// loop. Same per-ray semantics as intersect(), but the stream kernels evaluate rays in
    /// packets: the reported t may differ from intersect()'s in the last bits (measured: a few
    /// ULP). Embree errors are checked once per call.
    void intersect_many(const Ray<float>* rays, std::size_t n, std::optional<Hit<float>>* out, bool stream = true,
                        bool coherent = false) const;
    /// Any-hit of n rays into out[0..n) (rtcOccluded1M streams or an rtcOccluded1 loop).
    void occluded_many(const Ray<float>* rays, std::size_t n, bool* out, bool stream = true,
                       bool coherent = false) const;

    Mode mode() const noexcept;
    /// Number of primitives handed to Embree (invalid ones included).
    std::size_t size() const noexcept;
    /// Wall time of geometry creation, rtcCommitGeometry and rtcCommitScene (the BVH build), s.
    double build_seconds() const noexcept;
    /// Peak bytes the device allocated (buffers and acceleration structure), from Embree's
    /// device memory monitor callback (rtcSetDeviceMemoryMonitorFunction).
    std::size_t memory_bytes() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace rayproof::embree
