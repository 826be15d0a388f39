// conformance/runner/bezier_conformance.cpp — the Bézier-patch families: bezier_method::newton and
// ::clipping on the teapot and random patches against the certified reference.
#include "bezier_conformance.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <rayproof/bezier/intersect.hpp>
#include <rayproof/scene/teapot.hpp>

#include "bezier_cases.hpp"
#include "bezier_oracle.hpp"
#include "oracle_inputs.hpp"
#include "parallel.hpp"
#include "shape_runner.hpp"
#include "statistics.hpp"

namespace rayproof::conformance {
namespace {

namespace rc = rayproof::cases;
namespace ro = rayproof::oracle;
using Clock = std::chrono::steady_clock;

template <class T>
ro::BezierPatchInput patch_input(const BicubicPatch<T>& p)
{
    ro::BezierPatchInput in{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 3; ++k) in.P[i][j][k] = double(p.P[i][j][k]);
    return in;
}

template <class T>
BicubicPatch<double> widen(const BicubicPatch<T>& p)
{
    BicubicPatch<double> q;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) q.P[i][j] = Vec3<double>(double(p.P[i][j].x), double(p.P[i][j].y), double(p.P[i][j].z));
    return q;
}

/// One scene (the teapot, or one random patch) in every form the loop needs.
template <class T>
struct Scene {
    std::vector<BezierPatchAccel<T>> accels;
    std::vector<ro::BezierPatchInput> inputs;
    std::vector<BicubicPatch<double>> wide;
    std::vector<std::array<bool, 4>> shared; // edges shared with another patch of the scene
};

template <class T>
Scene<T> make_scene(const std::vector<BicubicPatch<T>>& patches)
{
    Scene<T> s;
    for (const auto& p : patches) {
        s.accels.emplace_back(p);
        s.inputs.push_back(patch_input(p));
        s.wide.push_back(widen(p));
    }
    s.shared = rc::bezier_shared_edges(patches);
    return s;
}

/// The method's closest hit over the scene's patches (t_max shrinks to each hit found).
template <class T>
struct SceneHit {
    std::optional<Hit<T>> hit;
    int patch = -1;
    bool unresolved = false;
};

template <class T, class M>
SceneHit<T> scene_intersect(const Ray<T>& ray, const Scene<T>& s, M method)
{
    SceneHit<T> out;
    Ray<T> r = ray;
    for (std::size_t k = 0; k < s.accels.size(); ++k) {
        BezierDiagnostics dg;
        const auto h = intersect(r, s.accels[k], method, &dg);
        out.unresolved = out.unresolved || dg.unresolved();
        if (h) {
            out.hit = h;
            out.patch = int(k);
            r.t_max = h->t;
        }
    }
    return out;
}

template <class T, class M>
bool scene_occluded(const Ray<T>& ray, const Scene<T>& s, M method)
{
    for (const auto& a : s.accels)
        if (occluded(ray, a, method)) return true;
    return false;
}

/// What the loop needs from the reference for one case, plus band data at its root.
struct RefCase {
    ro::BezierAnswer a;
    double tol = 0;       // bezier_tolerance of the reference's patch (hits, undecided)
    double cos = 1;       // |n·d|/|d| at the root (hits)
    double free_dist = 0; // object-space distance of the root from the nearest free edge (hits)
};

template <class T>
RefCase reference(const rc::BezierCase<T>& c, const Scene<T>& s)
{
    RefCase rcase;
    rcase.a = ro::solve_bezier_set(ray_input(c.ray), s.inputs, std::is_same_v<T, float> ? ro::Precision::float32
                                                                                        : ro::Precision::float64);
    if (rcase.a.patch >= 0) {
        const std::size_t k = std::size_t(rcase.a.patch);
        rcase.tol = double(bezier_tolerance(c.ray, s.accels[k]));
        if (rcase.a.outcome == ro::BezierOutcome::hit) {
            const double u = 0.5 * (rcase.a.u_lo + rcase.a.u_hi), v = 0.5 * (rcase.a.v_lo + rcase.a.v_hi);
            const Vec3<double> d(double(c.ray.direction.x), double(c.ray.direction.y), double(c.ray.direction.z));
            const Vec3<double> n = normal(s.wide[k], u, v, Vec3<double>(0, 0, 1));
            rcase.cos = std::fabs(glm::dot(n, d)) / glm::length(d);
            const double su = glm::length(derivative_u(s.wide[k], u, v)), sv = glm::length(derivative_v(s.wide[k], u, v));
            const double dist[4] = {u * su, (1 - u) * su, v * sv, (1 - v) * sv};
            rcase.free_dist = std::numeric_limits<double>::infinity();
            for (int e = 0; e < 4; ++e)
                if (!s.shared[k][std::size_t(e)]) rcase.free_dist = std::min(rcase.free_dist, dist[e]);
        }
    }
    return rcase;
}

/// Pixel/case verdict codes (ErrorImage::code).
enum Code : std::uint8_t { agree = 0, false_hit = 1, false_miss = 2, wrong_t = 3, undecided = 4 };

struct Judged {
    std::uint8_t code = agree;
    float err = -1; // t error in tolerance units (both hit)
};

template <class T>
Judged judge(const rc::BezierCase<T>& c, const Scene<T>& s, const RefCase& ref, const SceneHit<T>& m, Row& row,
             std::vector<double>& errs)
{
    Judged j;
    Record& r = row.record;
    Diagnostics& d = row.diag;
    if (m.unresolved) ++d.bezier_failures;
    if (m.hit) {
        if (!detail::finite_hit(*m.hit)) {
            ++d.nan_hits;
            ++r.false_hits;
            j.code = false_hit;
            return j;
        }
        // the contract: the ray point at t within 4·tol of S(u, v) (certified enclosure)
        const std::size_t k = std::size_t(m.patch);
        const double tol_m = double(bezier_tolerance(c.ray, s.accels[k]));
        const auto dist = ro::bezier_ray_point_distance(ray_input(c.ray), s.inputs[k], double(m.hit->t),
                                                        double(m.hit->u), double(m.hit->v));
        if (dist.first > 4 * tol_m) ++d.bezier_far_hits;
    }
    switch (ref.a.outcome) {
    case ro::BezierOutcome::invalid:
        if (m.hit) {
            ++d.invalid_hits;
            ++r.false_hits;
            j.code = false_hit;
        }
        return j;
    case ro::BezierOutcome::undecided:
        ++d.bezier_undecided;
        j.code = undecided;
        return j;
    case ro::BezierOutcome::miss:
        if (m.hit) {
            ++r.false_hits;
            j.code = false_hit;
        }
        return j;
    case ro::BezierOutcome::hit: break;
    }
    const double dlen = glm::length(Vec3<double>(double(c.ray.direction.x), double(c.ray.direction.y), double(c.ray.direction.z)));
    if (!m.hit) {
        ++r.false_misses;
        j.code = false_miss;
        const bool in_band = ref.cos < 0.05 || ref.free_dist <= 16 * ref.tol / ref.cos;
        if (!m.unresolved && !in_band) ++d.bezier_silent_misses;
        return j;
    }
    const double t = double(m.hit->t);
    const double off = t < ref.a.t_lo ? ref.a.t_lo - t : (t > ref.a.t_hi ? t - ref.a.t_hi : 0.0);
    const double e = off * dlen / ref.tol;
    if (e > 4 / std::max(ref.cos, 0x1p-20)) {
        ++r.wrong_closest;
        j.code = wrong_t;
        j.err = float(e);
        return j;
    }
    ++d.hits_compared;
    errs.push_back(e);
    j.err = float(e);
    return j;
}

template <class T, class M>
void run_method(const char* family, M method, const std::vector<rc::BezierCase<T>>& cases,
                const std::vector<const Scene<T>*>& scenes, const std::vector<RefCase>& refs, const Options& o,
                Results& res, ErrorImage* image)
{
    if (!detail::selected(o.methods, M::name)) return;
    const std::size_t n = cases.size();
    const std::size_t workers = static_cast<std::size_t>(std::max(1, o.threads));
    std::vector<Row> rows(workers);
    std::vector<std::vector<double>> errs(workers);
    if (image) {
        image->method = M::name;
        image->precision = precision_name<T>();
        image->code.assign(n, 0);
        image->ulp.assign(n, -1);
        image->oracle_hit.assign(n, 0);
    }
    parallel_for(n, o.threads, [&](std::size_t b, std::size_t e, int w) {
        for (std::size_t i = b; i < e; ++i) {
            const Scene<T>& s = *scenes[cases[i].scene];
            const SceneHit<T> h = scene_intersect(cases[i].ray, s, method);
            Row& row = rows[std::size_t(w)];
            if (scene_occluded(cases[i].ray, s, method) != h.hit.has_value()) ++row.diag.occluded_mismatch;
            const Judged j = judge(cases[i], s, refs[i], h, row, errs[std::size_t(w)]);
            if (image) {
                image->code[i] = j.code;
                image->ulp[i] = j.err;
                const auto oc = refs[i].a.outcome;
                image->oracle_hit[i] = oc == ro::BezierOutcome::hit ? 1 : oc == ro::BezierOutcome::undecided ? 2 : 0;
            }
        }
    }, 16);
    Row total;
    std::vector<double> all;
    for (std::size_t w = 0; w < workers; ++w) {
        merge(total, rows[w]);
        all.insert(all.end(), errs[w].begin(), errs[w].end());
    }
    if (image) { // the image is reported through Results::bezier_images, not as a row
        std::uint64_t counts[5] = {0, 0, 0, 0, 0};
        for (std::uint8_t c : image->code) ++counts[c];
        if (o.verbose)
            std::fprintf(stderr, "[conformance] teapot error image %s %s %dx%d: agree %llu, false hit %llu, false miss %llu, "
                         "wrong t %llu, undecided %llu\n", precision_name<T>(), M::name, image->width, image->height,
                         (unsigned long long)counts[0], (unsigned long long)counts[1], (unsigned long long)counts[2],
                         (unsigned long long)counts[3], (unsigned long long)counts[4]);
        return;
    }
    total.record.method = M::name;
    total.record.precision = precision_name<T>();
    total.record.family = family;
    total.record.cases = n;
    const Quantiles q = quantiles(all);
    total.record.ulp_median = q.median;
    total.record.ulp_p99 = q.p99;
    total.record.ulp_max = q.max;
    // Timing: wall time per scene query (closest hit over the scene's patches), one thread.
    std::uint64_t sink = 0, reps = 0;
    const auto t0 = Clock::now();
    double elapsed = 0;
    do {
        for (std::size_t i = 0; i < n; ++i) {
            const SceneHit<T> h = scene_intersect(cases[i].ray, *scenes[cases[i].scene], method);
            if (h.hit) {
                T t = h.hit->t;
                std::uint64_t bits = 0;
                std::memcpy(&bits, &t, sizeof(T));
                sink += bits;
            }
        }
        ++reps;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (elapsed < o.min_timing_seconds && n > 0);
    total.record.ns_per_test = n ? elapsed * 1e9 / double(reps * n) : 0;
    if (sink == 42) std::fputc(' ', stderr); // keep the timed work observable
    if (o.verbose)
        std::fprintf(stderr, "[conformance] %s %s %s: undecided %llu, failures reported %llu, silent false misses %llu, "
                     "hits beyond 4 tol %llu\n", family, precision_name<T>(), M::name,
                     (unsigned long long)total.diag.bezier_undecided, (unsigned long long)total.diag.bezier_failures,
                     (unsigned long long)total.diag.bezier_silent_misses, (unsigned long long)total.diag.bezier_far_hits);
    res.rows.push_back(total);
}

template <class T>
std::vector<RefCase> references(const std::vector<rc::BezierCase<T>>& cases, const std::vector<const Scene<T>*>& scenes,
                                const Options& o)
{
    std::vector<RefCase> refs(cases.size());
    parallel_for(cases.size(), o.threads, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t i = b; i < e; ++i) refs[i] = reference(cases[i], *scenes[cases[i].scene]);
    }, 16);
    return refs;
}

bool wanted(const Options& o, const std::string& name)
{
    return o.families.empty() || detail::selected(o.families, name) || detail::selected(o.families, "bezier");
}

template <class T>
void run_precision(const Options& o, Results& res)
{
    const auto teapot_patches = make_teapot<T>();
    const auto random_patches = rc::random_bezier_patches<T>(rc::bezier_random_patch_count, o.seed);
    const Scene<T> teapot = make_scene(teapot_patches);
    std::vector<Scene<T>> singles;
    singles.reserve(random_patches.size());
    for (const auto& p : random_patches) singles.push_back(make_scene(std::vector<BicubicPatch<T>>{p}));
    std::vector<const Scene<T>*> scenes{&teapot};
    for (const auto& s : singles) scenes.push_back(&s);
    const std::size_t n = std::max<std::size_t>(1, std::size_t(100000 * o.scale));
    for (int f = 0; f < rc::bezier_family_count; ++f) {
        const auto fam = static_cast<rc::BezierFamily>(f);
        const char* name = rc::bezier_family_name(fam);
        if (!wanted(o, name)) continue;
        const auto t0 = Clock::now();
        const auto cases = rc::bezier_cases<T>(fam, n, o.seed, teapot_patches, random_patches);
        const std::vector<RefCase> refs = references(cases, scenes, o);
        const double ref_s = std::chrono::duration<double>(Clock::now() - t0).count();
        if (o.verbose) {
            std::uint64_t cls[4] = {0, 0, 0, 0};
            std::uint32_t boxes = 0;
            for (const auto& r : refs) {
                ++cls[static_cast<int>(r.a.outcome)];
                boxes = std::max(boxes, r.a.boxes);
            }
            std::fprintf(stderr, "[conformance] %s %s: reference %.1f s (%.1f us/case): %llu hit, %llu miss, %llu undecided, "
                         "%llu invalid; max boxes %u\n", name, precision_name<T>(), ref_s, 1e6 * ref_s / double(n),
                         (unsigned long long)cls[2], (unsigned long long)cls[1], (unsigned long long)cls[3],
                         (unsigned long long)cls[0], boxes);
        }
        run_method<T>(name, bezier_method::newton, cases, scenes, refs, o, res, nullptr);
        run_method<T>(name, bezier_method::clipping, cases, scenes, refs, o, res, nullptr);
    }
    if (o.image_size > 0 && (wanted(o, "bezier_teapot_camera") || detail::selected(o.families, "bezier_image"))) {
        const auto cases = rc::teapot_image_rays<T>(o.image_size);
        const std::vector<RefCase> refs = references(cases, scenes, o);
        for (int m = 0; m < 2; ++m) {
            ErrorImage img;
            img.width = img.height = o.image_size;
            if (m == 0) run_method<T>("image", bezier_method::newton, cases, scenes, refs, o, res, &img);
            else run_method<T>("image", bezier_method::clipping, cases, scenes, refs, o, res, &img);
            if (!img.code.empty()) res.bezier_images.push_back(std::move(img));
        }
    }
}

} // namespace

void run_bezier_conformance(const Options& options, Results& results)
{
    bool any = options.families.empty() || detail::selected(options.families, "bezier_image");
    for (int f = 0; f < rc::bezier_family_count; ++f)
        any = any || wanted(options, rc::bezier_family_name(static_cast<rc::BezierFamily>(f)));
    if (!any) return;
    const auto t0 = Clock::now();
    run_precision<float>(options, results);
    run_precision<double>(options, results);
    results.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void write_bezier_error_images(const std::string& dir, const Results& results)
{
    std::map<std::string, std::vector<const ErrorImage*>> by_precision;
    for (const ErrorImage& img : results.bezier_images) by_precision[img.precision].push_back(&img);
    for (const auto& [prec, imgs] : by_precision) {
        const std::string path = dir + "/teapot_error_" + prec + ".csv";
        std::ofstream f(path);
        if (!f) throw std::runtime_error("cannot write " + path);
        f << std::setprecision(9);
        const ErrorImage& first = *imgs.front();
        f << "# teapot " << first.width << "x" << first.height
          << " primary rays vs the certified reference; code 0 agree, 1 false hit, 2 false miss, 3 wrong t, 4 undecided;"
             " err = t error in tolerance units\n";
        f << "x,y,oracle_hit";
        for (const ErrorImage* img : imgs) f << ',' << img->method << "_code," << img->method << "_err";
        f << '\n';
        for (int y = 0; y < first.height; ++y)
            for (int x = 0; x < first.width; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(first.width) + std::size_t(x);
                f << x << ',' << y << ',' << int(first.oracle_hit[i]);
                for (const ErrorImage* img : imgs) f << ',' << int(img->code[i]) << ',' << img->ulp[i];
                f << '\n';
            }
    }
}

} // namespace rayproof::conformance
