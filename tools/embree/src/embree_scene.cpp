// tools/embree/src/embree_scene.cpp — rayproof::embree::Scene over Embree 3's C API.
#include "rayproof_embree/embree_scene.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

#if defined(__SSE2__) || defined(_M_X64)
#include <pmmintrin.h>
#include <xmmintrin.h>
#define RAYPROOF_EMBREE_HAS_MXCSR 1
#else
#define RAYPROOF_EMBREE_HAS_MXCSR 0
#endif

namespace rayproof::embree {
namespace {

// ---- the floating-point environment Embree expects -------------------------------------------

/// Sets FTZ and DAZ (Embree 3 manual: "for best performance ... set the flush-to-zero and
/// denormals-are-zero modes") for its lifetime and restores the caller's MXCSR afterwards.
class FtzDazScope {
public:
    FtzDazScope() noexcept
    {
#if RAYPROOF_EMBREE_HAS_MXCSR
        saved_ = _mm_getcsr();
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
    }
    ~FtzDazScope()
    {
#if RAYPROOF_EMBREE_HAS_MXCSR
        _mm_setcsr(saved_);
#endif
    }
    FtzDazScope(const FtzDazScope&) = delete;
    FtzDazScope& operator=(const FtzDazScope&) = delete;

private:
    unsigned saved_ = 0;
};

const char* error_name(RTCError e) noexcept
{
    switch (e) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "unknown RTCError";
}

constexpr std::size_t stream_chunk = 256; // rays per rtcIntersect1M / rtcOccluded1M call

} // namespace

const char* mode_name(Mode mode) noexcept { return mode == Mode::robust ? "embree_robust" : "embree_fast"; }

struct Scene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    Mode mode = Mode::fast;
    bool triangles = false;
    std::size_t size = 0;
    double build_seconds = 0;
    std::atomic<std::int64_t> bytes{0}, peak{0};
    std::mutex message_mutex;
    std::string message; // Embree's text of the last error (device error callback)

    ~Impl()
    {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }

    static void on_error(void* user, RTCError code, const char* text)
    {
        auto* self = static_cast<Impl*>(user);
        const std::lock_guard<std::mutex> lock(self->message_mutex);
        self->message = std::string(error_name(code)) + ": " + (text ? text : "");
    }

    static bool on_memory(void* user, ssize_t delta, bool /*post*/)
    {
        auto* self = static_cast<Impl*>(user);
        const std::int64_t now = self->bytes.fetch_add(std::int64_t(delta)) + std::int64_t(delta);
        std::int64_t p = self->peak.load();
        while (now > p && !self->peak.compare_exchange_weak(p, now)) {
        }
        return true; // never refuse an allocation
    }

    /// Throws Error when the device holds an error (rtcGetDeviceError clears it).
    void check(const char* where)
    {
        const RTCError e = rtcGetDeviceError(device);
        if (e == RTC_ERROR_NONE) return;
        std::string text;
        {
            const std::lock_guard<std::mutex> lock(message_mutex);
            text = message;
        }
        throw Error(std::string("rayproof::embree: ") + where + " failed with " + error_name(e) +
                    (text.empty() ? std::string() : " (" + text + ")"));
    }

    void open(Mode m, unsigned threads)
    {
        mode = m;
        const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : std::string();
        device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
        if (!device)
            throw Error(std::string("rayproof::embree: rtcNewDevice failed with ") + error_name(rtcGetDeviceError(nullptr)));
        rtcSetDeviceErrorFunction(device, &Impl::on_error, this);
        rtcSetDeviceMemoryMonitorFunction(device, &Impl::on_memory, this);
        scene = rtcNewScene(device);
        check("rtcNewScene");
        rtcSetSceneFlags(scene, m == Mode::robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
        check("rtcSetSceneFlags");
    }

    void attach_and_commit(RTCGeometry geometry)
    {
        if (geometry) {
            rtcCommitGeometry(geometry);
            rtcAttachGeometry(scene, geometry);
            rtcReleaseGeometry(geometry);
            check("rtcCommitGeometry");
        }
        rtcCommitScene(scene);
        check("rtcCommitScene");
    }

    // rayproof ray -> Embree ray; false when the ray is outside Embree's domain (answered: miss).
    static bool to_rtc(const Ray<float>& r, RTCRay& e) noexcept
    {
        if (!is_valid(r) || !(r.t_min >= 0.0f)) return false;
        e.org_x = r.origin.x;
        e.org_y = r.origin.y;
        e.org_z = r.origin.z;
        e.tnear = r.t_min == 0.0f ? 0.0f : r.t_min; // -0 -> +0
        e.dir_x = r.direction.x;
        e.dir_y = r.direction.y;
        e.dir_z = r.direction.z;
        e.time = 0.0f;
        e.tfar = r.t_max;
        e.mask = 0xFFFFFFFFu;
        e.id = 0;
        e.flags = 0;
        return true;
    }

    static void clear_hit(RTCHit& h) noexcept
    {
        h.geomID = RTC_INVALID_GEOMETRY_ID;
        h.primID = RTC_INVALID_GEOMETRY_ID;
        h.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }

    std::optional<Hit<float>> to_hit(const RTCRayHit& rh) const noexcept
    {
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
        Hit<float> h;
        h.t = rh.ray.tfar;
        const Vec3<float> ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        const float len = glm::length(ng);
        h.normal = len > 0.0f && std::isfinite(len) ? ng / len : ng;
        h.primitive = rh.hit.primID;
        if (triangles) {
            h.u = rh.hit.u;
            h.v = rh.hit.v;
        }
        return h;
    }
};

Scene::Scene(const std::vector<Sphere<float>>& spheres, Mode mode, unsigned build_threads) : impl_(new Impl)
{
    const FtzDazScope ftz;
    impl_->open(mode, build_threads); // device creation (TBB start-up) is not build time
    const auto t0 = std::chrono::steady_clock::now();
    impl_->size = spheres.size();
    RTCGeometry g = nullptr;
    if (!spheres.empty()) {
        g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        impl_->check("rtcNewGeometry(SPHERE_POINT)");
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), spheres.size()));
        if (!v) {
            rtcReleaseGeometry(g);
            impl_->check("rtcSetNewGeometryBuffer(vertex)");
            throw Error("rayproof::embree: rtcSetNewGeometryBuffer returned no buffer");
        }
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            v[4 * i + 0] = spheres[i].center.x;
            v[4 * i + 1] = spheres[i].center.y;
            v[4 * i + 2] = spheres[i].center.z;
            v[4 * i + 3] = spheres[i].radius;
        }
    }
    impl_->attach_and_commit(g);
    impl_->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Scene::Scene(const TriangleMesh<float>& mesh, Mode mode, unsigned build_threads) : impl_(new Impl)
{
    for (const auto& t : mesh.triangles)
        for (std::uint32_t k : t)
            if (k >= mesh.vertices.size())
                throw std::invalid_argument("rayproof::embree: triangle vertex index out of range");
    const FtzDazScope ftz;
    impl_->open(mode, build_threads); // device creation (TBB start-up) is not build time
    const auto t0 = std::chrono::steady_clock::now();
    impl_->triangles = true;
    impl_->size = mesh.triangles.size();
    RTCGeometry g = nullptr;
    if (!mesh.triangles.empty()) {
        g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        impl_->check("rtcNewGeometry(TRIANGLE)");
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), mesh.vertices.size()));
        auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(unsigned), mesh.triangles.size()));
        if (!v || !ix) {
            rtcReleaseGeometry(g);
            impl_->check("rtcSetNewGeometryBuffer");
            throw Error("rayproof::embree: rtcSetNewGeometryBuffer returned no buffer");
        }
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            v[3 * i + 0] = mesh.vertices[i].x;
            v[3 * i + 1] = mesh.vertices[i].y;
            v[3 * i + 2] = mesh.vertices[i].z;
        }
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
            for (int k = 0; k < 3; ++k) ix[3 * i + std::size_t(k)] = mesh.triangles[i][std::size_t(k)];
    }
    impl_->attach_and_commit(g);
    impl_->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

std::optional<Hit<float>> Scene::intersect(const Ray<float>& ray) const
{
    RTCRayHit rh;
    if (!Impl::to_rtc(ray, rh.ray)) return std::nullopt;
    Impl::clear_hit(rh.hit);
    const FtzDazScope ftz;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(impl_->scene, &ctx, &rh);
    return impl_->to_hit(rh);
}

bool Scene::occluded(const Ray<float>& ray) const
{
    RTCRay r;
    if (!Impl::to_rtc(ray, r)) return false;
    const FtzDazScope ftz;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcOccluded1(impl_->scene, &ctx, &r);
    return r.tfar == -std::numeric_limits<float>::infinity(); // Embree's "occluded" marker
}

void Scene::intersect_many(const Ray<float>* rays, std::size_t n, std::optional<Hit<float>>* out, bool stream,
                           bool coherent) const
{
    const FtzDazScope ftz;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRayHit buf[stream_chunk];
    std::uint32_t slot[stream_chunk];
    for (std::size_t b = 0; b < n; b += stream_chunk) {
        const std::size_t e = std::min(n, b + stream_chunk);
        unsigned m = 0;
        for (std::size_t i = b; i < e; ++i) {
            out[i].reset();
            if (!Impl::to_rtc(rays[i], buf[m].ray)) continue;
            Impl::clear_hit(buf[m].hit);
            if (!stream) {
                rtcIntersect1(impl_->scene, &ctx, &buf[m]);
                out[i] = impl_->to_hit(buf[m]);
                continue;
            }
            slot[m++] = std::uint32_t(i - b);
        }
        if (!stream || m == 0) continue;
        rtcIntersect1M(impl_->scene, &ctx, buf, m, sizeof(RTCRayHit));
        for (unsigned k = 0; k < m; ++k) out[b + slot[k]] = impl_->to_hit(buf[k]);
    }
    impl_->check("rtcIntersect1M");
}

void Scene::occluded_many(const Ray<float>* rays, std::size_t n, bool* out, bool stream, bool coherent) const
{
    const FtzDazScope ftz;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRay buf[stream_chunk];
    std::uint32_t slot[stream_chunk];
    constexpr float occluded_marker = -std::numeric_limits<float>::infinity();
    for (std::size_t b = 0; b < n; b += stream_chunk) {
        const std::size_t e = std::min(n, b + stream_chunk);
        unsigned m = 0;
        for (std::size_t i = b; i < e; ++i) {
            out[i] = false;
            if (!Impl::to_rtc(rays[i], buf[m])) continue;
            if (!stream) {
                rtcOccluded1(impl_->scene, &ctx, &buf[m]);
                out[i] = buf[m].tfar == occluded_marker;
                continue;
            }
            slot[m++] = std::uint32_t(i - b);
        }
        if (!stream || m == 0) continue;
        rtcOccluded1M(impl_->scene, &ctx, buf, m, sizeof(RTCRay));
        for (unsigned k = 0; k < m; ++k) out[b + slot[k]] = buf[k].tfar == occluded_marker;
    }
    impl_->check("rtcOccluded1M");
}

Mode Scene::mode() const noexcept { return impl_->mode; }
std::size_t Scene::size() const noexcept { return impl_->size; }
double Scene::build_seconds() const noexcept { return impl_->build_seconds; }
std::size_t Scene::memory_bytes() const noexcept { return std::size_t(std::max<std::int64_t>(0, impl_->peak.load())); }

} // namespace rayproof::embree
