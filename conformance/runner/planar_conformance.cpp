// conformance/runner/planar_conformance.cpp — issue 3's families against the planar oracle.
#include "planar_conformance.hpp"

#include <chrono>
#include <cstdio>
#include <tuple>

#include <rayproof/rayproof.hpp>
#include <rayproof/scene/icosphere.hpp>

#include "candidate_bvh.hpp"
#include "mesh_cases.hpp"
#include "oracle_inputs.hpp"
#include "planar_cases.hpp"
#include "planar_oracle.hpp"
#include "shape_runner.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

ExactAnswer from(ro::PlanarVerdict v, const ro::ExactRoot& t)
{
    ExactAnswer a;
    a.invalid = v == ro::PlanarVerdict::invalid;
    a.hit = v == ro::PlanarVerdict::hit;
    a.t = t;
    return a;
}

std::size_t scaled(double base, double scale) { return std::max<std::size_t>(1, std::size_t(base * scale)); }

bool want(const Options& o, const std::string& f)
{
    return detail::selected(o.families, f);
}

// ---- planes, polygons, triangles: the generic loop ------------------------------------------

template <class T>
void run_plane(const Options& o, Results& res)
{
    const auto cases = rc::plane_cases<T>(scaled(200000, o.scale), o.seed);
    auto solve = [](const rc::ShapeCase<T, Plane<T>>& k) {
        ro::PlaneInput p{};
        for (int i = 0; i < 3; ++i) p.normal[i] = double(k.shape.normal[i]);
        p.d = double(k.shape.d);
        const ro::PlaneAnswer a = ro::solve_plane(ray_input(k.ray), p, ro::Faces::both, precision_of<T>());
        return from(a.verdict, a.t);
    };
    run_shape_family<T>("plane", cases, solve, std::make_tuple(plane_method::lecture, plane_method::certified), o, res);
}

template <class T>
void run_polygon(const Options& o, Results& res)
{
    const auto cases = rc::polygon_cases<T>(scaled(200000, o.scale), o.seed);
    auto solve = [](const rc::ShapeCase<T, Polygon<T>>& k) {
        ro::PlaneInput p{};
        for (int i = 0; i < 3; ++i) p.normal[i] = double(k.shape.plane.normal[i]);
        p.d = double(k.shape.plane.d);
        std::vector<ro::Point3> v;
        for (const auto& q : k.shape.vertices) v.push_back(point(q));
        const ro::PolygonAnswer a = ro::solve_polygon(ray_input(k.ray), p, v, ro::Faces::both, precision_of<T>());
        return from(a.verdict, a.t);
    };
    run_shape_family<T>("polygon", cases, solve, std::make_tuple(polygon_method::projected, polygon_method::certified),
                        o, res);
}

template <class T>
void run_triangle(const Options& o, Results& res)
{
    const auto cases = rc::triangle_cases<T>(scaled(300000, o.scale), o.seed);
    auto solve = [](const rc::ShapeCase<T, Triangle<T>>& k) {
        const ro::TriangleAnswer a = ro::solve_triangle(ray_input(k.ray), point(k.shape.v0), point(k.shape.v1),
                                                        point(k.shape.v2), precision_of<T>());
        return from(a.verdict, a.t);
    };
    run_shape_family<T>("triangle", cases, solve,
                        std::make_tuple(triangle_method::moller_trumbore, triangle_method::watertight,
                                        triangle_method::certified),
                        o, res);
}

// ---- boxes: the node test (slab_test against the exact overlap) and the primitive ------------

template <class T>
void run_box(const Options& o, Results& res)
{
    const auto cases = rc::box_cases<T>(scaled(300000, o.scale), o.seed);
    auto solve = [](const rc::ShapeCase<T, Box<T>>& k) {
        const double lo[3] = {double(k.shape.lo.x), double(k.shape.lo.y), double(k.shape.lo.z)};
        const double hi[3] = {double(k.shape.hi.x), double(k.shape.hi.y), double(k.shape.hi.z)};
        const ro::BoxAnswer a = ro::solve_box(ray_input(k.ray), lo, hi, precision_of<T>());
        ExactAnswer e = from(a.verdict, a.t);
        e.hit = e.hit && a.boundary; // the primitive reports the first boundary point
        return e;
    };
    run_shape_family<T>("box", cases, solve, std::make_tuple(box_method::naive, box_method::robust), o, res);

    // Node test: slab_test vs the exact overlap of the closed segment [t_min, t_max] with the box
    // (the robust method's conservative contract). Per kind, so corners are visible on their own.
    const std::size_t n = cases.size();
    std::vector<std::uint8_t> exact(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) {
            const auto& k = cases[i];
            const double lo[3] = {double(k.shape.lo.x), double(k.shape.lo.y), double(k.shape.lo.z)};
            const double hi[3] = {double(k.shape.hi.x), double(k.shape.hi.y), double(k.shape.hi.z)};
            exact[i] = ro::box_overlaps_exact(ray_input(k.ray), lo, hi, precision_of<T>(), true);
        }
    });
    std::vector<RaySlabs<T>> slabs(n);
    for (std::size_t i = 0; i < n; ++i) slabs[i] = make_ray_slabs(cases[i].ray);
    auto node = [&](auto method) {
        using M = decltype(method);
        if (!detail::selected(o.methods, M::name)) return;
        Row row;
        row.record.method = M::name;
        row.record.precision = precision_name<T>();
        row.record.family = "box_node";
        row.record.cases = n;
        for (std::size_t i = 0; i < n; ++i) {
            const bool h = slab_test(slabs[i], cases[i].shape, method);
            if (h && !exact[i]) ++row.record.false_hits;
            if (!h && exact[i]) ++row.record.false_misses;
        }
        std::uint64_t sink = 0, reps = 0;
        const auto t0 = Clock::now();
        double el = 0;
        do {
            for (std::size_t i = 0; i < n; ++i) sink += slab_test(slabs[i], cases[i].shape, method);
            ++reps;
            el = std::chrono::duration<double>(Clock::now() - t0).count();
        } while (el < o.min_timing_seconds);
        row.record.ns_per_test = el * 1e9 / double(reps * n);
        if (sink == 42) std::fputc(' ', stderr);
        res.rows.push_back(row);
    };
    node(box_method::naive);
    node(box_method::robust);
}

// ---- watertightness: rays aimed exactly at vertices and edges of closed meshes ---------------

struct MeshRayResult {
    bool any = false;
    std::uint32_t closest = 0;
    double t = 0;
    int at_closest = 0; // hits at exactly the closest t (duplicates when > 1)
};

template <class T, class M>
MeshRayResult method_on_candidates(const Ray<T>& ray, const TriangleMesh<T>& mesh,
                                   const std::vector<std::uint32_t>& cand, M method, Hit<T>& best)
{
    MeshRayResult r;
    for (std::uint32_t i : cand) {
        const auto& tri = mesh.triangles[i];
        const Triangle<T> t{mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
        const auto h = intersect(ray, t, method);
        if (!h) continue;
        if (!r.any || h->t < best.t) {
            r.any = true;
            r.closest = i;
            r.at_closest = 1;
            best = *h;
        } else if (h->t == best.t) {
            ++r.at_closest;
            if (i < r.closest) { // lowest index on ties, whatever the candidate order
                r.closest = i;
                best = *h;
            }
        }
    }
    r.t = double(best.t);
    return r;
}

template <class T>
void run_mesh(const NamedMesh& nm, rc::AimKind kind, const Options& o, Results& res)
{
    const TriangleMesh<double> snapped = rc::snap_to_float(nm.mesh);
    TriangleMesh<T> mesh;
    for (const auto& v : snapped.vertices) mesh.vertices.push_back(Vec3<T>(v));
    mesh.triangles = snapped.triangles;
    Box<double> bb;
    for (const auto& v : snapped.vertices) {
        bb.lo = glm::min(bb.lo, v);
        bb.hi = glm::max(bb.hi, v);
    }
    const double radius = 0.5 * glm::length(bb.hi - bb.lo);
    const std::size_t want_n = scaled(100000, o.scale);
    const auto rays = rc::aimed_rays<T>(snapped, kind, want_n, radius, o.seed);
    const std::string family = "mesh_" + nm.name + (kind == rc::AimKind::vertex ? "_vertex" : "_edge");

    ro::MeshInput mi;
    for (const auto& v : mesh.vertices) {
        mi.xyz.push_back(double(v.x));
        mi.xyz.push_back(double(v.y));
        mi.xyz.push_back(double(v.z));
    }
    for (const auto& t : mesh.triangles) mi.tri.insert(mi.tri.end(), t.begin(), t.end());
    const ro::MeshIndex index(std::move(mi));
    const CandidateBvh<T> bvh(mesh, 0x1p-18);
    const std::size_t n = rays.size();
    std::vector<ro::MeshAnswer> truth(n);
    std::vector<std::vector<std::uint32_t>> cand(n);
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) {
            truth[i] = ro::solve_mesh(ray_input(rays[i]), index, precision_of<T>());
            bvh.candidates(rays[i], cand[i]);
        }
    }, 64);

    auto one = [&](auto method) {
        using M = decltype(method);
        if (!detail::selected(o.methods, M::name)) return;
        std::vector<Row> rows(static_cast<std::size_t>(std::max(1, o.threads)));
        std::vector<std::vector<double>> ulps(rows.size());
        parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
            Row& row = rows[static_cast<std::size_t>(w)];
            for (std::size_t i = b; i < e; ++i) {
                Hit<T> best;
                const MeshRayResult m = method_on_candidates(rays[i], mesh, cand[i], method, best);
                const ro::MeshAnswer& x = truth[i];
                if (m.at_closest > 1) ++row.diag.duplicate_hits;
                if (x.index < 0) {
                    // Edge-on contacts only (crosses without a triangle hit) are excluded.
                    if (m.any && !x.crosses) ++row.record.false_hits;
                    if (x.crosses) ++row.diag.excluded_edge_on;
                    continue;
                }
                if (!m.any) {
                    ++row.record.false_misses;
                    // A hole: the exact ray passes through the surface there and the method hits
                    // nothing; a miss of a mere touch (silhouette) is a false miss, not a hole.
                    if (x.degree != 0) ++row.diag.holes;
                    else ++row.diag.touch_misses;
                    continue;
                }
                const bool among = std::binary_search(x.hits_at_t.begin(), x.hits_at_t.end(), m.closest);
                if (!among) {
                    ++row.record.wrong_closest;
                    continue;
                }
                ulps[static_cast<std::size_t>(w)].push_back(judge_agreed_hit(best, x.t, row.diag));
            }
        }, 64);
        Row total;
        std::vector<double> all;
        for (std::size_t w = 0; w < rows.size(); ++w) {
            merge(total, rows[w]);
            all.insert(all.end(), ulps[w].begin(), ulps[w].end());
        }
        total.record.method = M::name;
        total.record.precision = precision_name<T>();
        total.record.family = family;
        total.record.cases = n;
        const Quantiles q = quantiles(all);
        total.record.ulp_median = q.median;
        total.record.ulp_p99 = q.p99;
        total.record.ulp_max = q.max;
        // ns per candidate triangle test, single thread.
        std::uint64_t tests = 0, sink = 0, reps = 0;
        for (const auto& c : cand) tests += c.size();
        const auto t0 = Clock::now();
        double el = 0;
        do {
            for (std::size_t i = 0; i < n; ++i) {
                Hit<T> best;
                sink += method_on_candidates(rays[i], mesh, cand[i], method, best).any;
            }
            ++reps;
            el = std::chrono::duration<double>(Clock::now() - t0).count();
        } while (el < o.min_timing_seconds && tests > 0);
        total.record.ns_per_test = tests ? el * 1e9 / double(reps * tests) : 0;
        if (sink == 42) std::fputc(' ', stderr);
        res.rows.push_back(total);
    };
    one(triangle_method::moller_trumbore);
    one(triangle_method::watertight);
    one(triangle_method::certified);
}

template <class T>
void run_precision(const Options& o, const std::vector<NamedMesh>& meshes, Results& res)
{
    const auto log = [&](const std::string& what) {
        if (o.verbose) std::fprintf(stderr, "[conformance] %s %s\n", precision_name<T>(), what.c_str());
    };
    if (want(o, "plane")) { log("plane"); run_plane<T>(o, res); }
    if (want(o, "polygon")) { log("polygon"); run_polygon<T>(o, res); }
    if (want(o, "triangle")) { log("triangle"); run_triangle<T>(o, res); }
    if (want(o, "box")) { log("box"); run_box<T>(o, res); }
    if (want(o, "mesh"))
        for (const NamedMesh& m : meshes) {
            log("mesh " + m.name);
            run_mesh<T>(m, rc::AimKind::vertex, o, res);
            run_mesh<T>(m, rc::AimKind::edge, o, res);
        }
}

} // namespace

void run_planar_conformance(const Options& options, const std::vector<NamedMesh>& meshes, Results& results)
{
    const auto t0 = Clock::now();
    run_precision<float>(options, meshes, results);
    run_precision<double>(options, meshes, results);
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace rayproof::conformance
