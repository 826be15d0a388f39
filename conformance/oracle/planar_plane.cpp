// conformance/oracle/planar_plane.cpp — exact ray–plane and ray–polygon classification (plane
// parameter, then the normative crossing test on the exact hit point).
#include <cmath>
#include <optional>
#include <stdexcept>

#include "detail/oracle_internal.hpp"

namespace rayproof::oracle {

using CGAL::Gmpq;
using detail::I;
using detail::Ring;

namespace {

// ---- plane ----------------------------------------------------------------------------------

// Exact num = -(d + n·e) and den = n·dir (Mpzf).
struct PlaneExact {
    Ring num, den;
    PlaneExact(const RayInput& r, const PlaneInput& p)
    {
        Ring s(p.d);
        Ring q(0);
        for (int k = 0; k < 3; ++k) {
            s = s + Ring(p.normal[k]) * Ring(r.origin[k]);
            q = q + Ring(p.normal[k]) * Ring(r.direction[k]);
        }
        num = -s;
        den = q;
    }
    // Exact sign of t - x for t = num/den (den != 0): sign(num - x·den)·sign(den).
    int compare_t(double x) const { return detail::ring_sign(num - Ring(x) * den) * detail::ring_sign(den); }
    Gmpq t() const { return detail::to_gmpq(num) / detail::to_gmpq(den); }
};

// The filtered plane decision on (t0, t1]; on a hit, t_enc encloses t and `front` is set.
struct PlaneDecision {
    bool hit = false;
    bool front = false;
    I t_enc;
};

PlaneDecision decide_plane(const RayInput& r, const PlaneInput& p, Faces faces, double t0, double t1,
                           std::optional<PlaneExact>& exact)
{
    PlaneDecision out;
    int sd = detail::uncertain;
    bool have_enc = false; // out.t_enc encloses t (den's interval excludes 0)
    {
        detail::UpwardScope up;
        const I den = I(p.normal[0]) * I(r.direction[0]) + I(p.normal[1]) * I(r.direction[1]) +
                      I(p.normal[2]) * I(r.direction[2]);
        const I num = -(I(p.d) + I(p.normal[0]) * I(r.origin[0]) + I(p.normal[1]) * I(r.origin[1]) +
                        I(p.normal[2]) * I(r.origin[2]));
        sd = detail::certain_sign(den);
        if (sd == 1 || sd == -1) {
            out.t_enc = num / den;
            have_enc = true;
        }
    }
    auto get_exact = [&]() -> const PlaneExact& {
        if (!exact) exact.emplace(r, p);
        return *exact;
    };
    if (sd == detail::uncertain) sd = detail::ring_sign(get_exact().den);
    if (sd == 0) return out; // parallel (or in the plane): never a hit
    if (faces == Faces::front && sd > 0) return out;
    if (!have_enc) { // enclose t from the exact values (den != 0 exactly)
        const I n = detail::ring_interval(get_exact().num), dd = detail::ring_interval(get_exact().den);
        detail::UpwardScope up;
        out.t_enc = n / dd;
    }
    // t > t0 and t <= t1: enclosure first, exact sign of (num - x·den)·sign(den) when undecided.
    int lo = detail::above(out.t_enc, t0);
    if (lo == 0) lo = get_exact().compare_t(t0) > 0 ? 1 : -1;
    if (lo < 0) return out;
    int hi = detail::above(out.t_enc, t1);
    if (hi == 0) hi = get_exact().compare_t(t1) > 0 ? 1 : -1;
    if (hi > 0) return out;
    out.hit = true;
    out.front = sd < 0;
    return out;
}

void check_plane_precision(const RayInput& r, const PlaneInput& p, Precision precision)
{
    detail::check_ray_precision(r, precision);
    const double v[] = {p.normal[0], p.normal[1], p.normal[2], p.d};
    detail::check_precision(v, 4, precision);
}

// ---- polygon --------------------------------------------------------------------------------

// The two kept coordinates of the projection dropping axis k, in increasing index order.
void kept_axes(int k, int& ix, int& iy)
{
    ix = k == 0 ? 1 : 0;
    iy = k == 2 ? 1 : 2;
}

// Franklin's crossing test, exactly: condition (1) and (2) of the normative rule for one edge.
bool crosses_exact(const Gmpq& x, const Gmpq& y, double ax, double ay, double bx, double by)
{
    const Gmpq gay(ay), gby(by);
    if ((gay > y) == (gby > y)) return false;
    const int s = by > ay ? 1 : -1; // b.y != a.y by (1)
    const Gmpq lhs = (x - Gmpq(ax)) * (gby - gay);
    const Gmpq rhs = (y - gay) * (Gmpq(bx) - Gmpq(ax));
    return s > 0 ? lhs < rhs : lhs > rhs;
}

// The filtered crossing test on the hit point enclosed by (qx, qy); `exact_point` yields the
// exact projected point on demand.
template <class ExactPoint>
bool inside_filtered(const I& qx, const I& qy, const std::vector<Point3>& v, int ix, int iy,
                     ExactPoint&& exact_point)
{
    bool inside = false;
    const std::size_t n = v.size();
    // "a.y > q.y": +1 certainly true, -1 certainly false, 0 undecided.
    auto above_q = [&](double ay) {
        if (std::isnan(qy.inf()) || std::isnan(qy.sup())) return 0;
        if (ay > qy.sup()) return 1;
        if (ay <= qy.inf()) return -1;
        return 0;
    };
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const double ax = v[j][ix], ay = v[j][iy], bx = v[i][ix], by = v[i][iy];
        int ca = above_q(ay), cb = above_q(by);
        if (ca != 0 && cb != 0) {
            if (ca == cb) continue; // (1) fails
        } else {
            const detail::NearestScope nearest;
            const std::pair<Gmpq, Gmpq>& q = exact_point();
            if ((Gmpq(ay) > q.second) == (Gmpq(by) > q.second)) continue; // (1) fails
        }
        // (2): s·((q.x - a.x)(b.y - a.y) - (q.y - a.y)(b.x - a.x)) < 0, s = sign(b.y - a.y).
        const int s = by > ay ? 1 : -1;
        const I x = (qx - I(ax)) * (I(by) - I(ay)) - (qy - I(ay)) * (I(bx) - I(ax));
        int sx = detail::certain_sign(x);
        if (sx == detail::uncertain) {
            const detail::NearestScope nearest;
            const std::pair<Gmpq, Gmpq>& q = exact_point();
            if (crosses_exact(q.first, q.second, ax, ay, bx, by)) inside = !inside;
            continue;
        }
        if (s * sx < 0) inside = !inside;
    }
    return inside;
}

bool polygon_values_valid(const std::vector<Point3>& vertices)
{
    if (vertices.size() < 3) return false;
    for (const Point3& p : vertices)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return false;
    return true;
}

} // namespace

// ---- plane API ------------------------------------------------------------------------------

PlanarVerdict classify_plane(const RayInput& ray, const PlaneInput& plane, Faces faces, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    check_plane_precision(ray, plane, precision);
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    if (rs == detail::RayState::invalid || !is_valid(plane)) return PlanarVerdict::invalid;
    if (rs == detail::RayState::empty) return PlanarVerdict::miss;
    std::optional<PlaneExact> exact;
    return decide_plane(ray, plane, faces, t0, t1, exact).hit ? PlanarVerdict::hit : PlanarVerdict::miss;
}

PlaneAnswer solve_plane(const RayInput& ray, const PlaneInput& plane, Faces faces, Precision precision)
{
    const detail::NearestScope clean;
    check_plane_precision(ray, plane, precision);
    PlaneAnswer out;
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    if (rs == detail::RayState::invalid || !is_valid(plane)) return out;
    out.verdict = PlanarVerdict::miss;
    if (rs == detail::RayState::empty) return out;
    std::optional<PlaneExact> exact;
    const PlaneDecision d = decide_plane(ray, plane, faces, t0, t1, exact);
    if (!d.hit) return out;
    if (!exact) exact.emplace(ray, plane);
    out.verdict = PlanarVerdict::hit;
    out.front_face = d.front;
    out.t = ExactRoot(exact->t());
    return out;
}

// ---- polygon API ----------------------------------------------------------------------------

bool point_in_polygon_exact(const Gmpq& x, const Gmpq& y, const std::vector<std::array<double, 2>>& vertices)
{
    const detail::NearestScope clean;
    const std::size_t n = vertices.size();
    for (const auto& p : vertices)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
            throw std::invalid_argument("rayproof::oracle: polygon vertex not finite");
    if (n < 3) return false;
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++)
        if (crosses_exact(x, y, vertices[j][0], vertices[j][1], vertices[i][0], vertices[i][1])) inside = !inside;
    return inside;
}

bool point_in_polygon_exact(const std::array<Gmpq, 3>& point, const double normal[3], const std::vector<Point3>& vertices)
{
    const PlaneInput plane{{normal[0], normal[1], normal[2]}, 0.0};
    if (!is_valid(plane)) throw std::invalid_argument("rayproof::oracle: polygon normal not finite and non-zero");
    int ix = 0, iy = 0;
    kept_axes(dominant_axis(normal), ix, iy);
    std::vector<std::array<double, 2>> v2;
    v2.reserve(vertices.size());
    for (const Point3& p : vertices) v2.push_back({p[ix], p[iy]});
    return point_in_polygon_exact(point[ix], point[iy], v2);
}

namespace {

// Shared body of classify_polygon / solve_polygon; fills `out` (t and point only if `full`).
void polygon_query(const RayInput& ray, const PlaneInput& plane, const std::vector<Point3>& vertices, Faces faces,
                   Precision precision, bool full, PolygonAnswer& out)
{
    check_plane_precision(ray, plane, precision);
    for (const Point3& p : vertices) detail::check_precision(p.data(), 3, precision);
    double t0 = 0, t1 = 0;
    const detail::RayState rs = detail::clamp_ray(ray, precision, t0, t1);
    out.verdict = PlanarVerdict::invalid;
    if (rs == detail::RayState::invalid || !is_valid(plane) || !polygon_values_valid(vertices)) return;
    out.verdict = PlanarVerdict::miss;
    out.axis = dominant_axis(plane.normal);
    if (rs == detail::RayState::empty) return;
    std::optional<PlaneExact> exact;
    const PlaneDecision d = decide_plane(ray, plane, faces, t0, t1, exact);
    if (!d.hit) return;
    int ix = 0, iy = 0;
    kept_axes(out.axis, ix, iy);
    std::optional<Gmpq> t_exact;
    std::optional<std::pair<Gmpq, Gmpq>> q_exact;
    auto exact_t = [&]() -> const Gmpq& {
        if (!t_exact) {
            if (!exact) exact.emplace(ray, plane);
            t_exact = exact->t();
        }
        return *t_exact;
    };
    auto exact_point = [&]() -> const std::pair<Gmpq, Gmpq>& {
        if (!q_exact) {
            const Gmpq& t = exact_t();
            q_exact.emplace(Gmpq(ray.origin[ix]) + t * Gmpq(ray.direction[ix]),
                            Gmpq(ray.origin[iy]) + t * Gmpq(ray.direction[iy]));
        }
        return *q_exact;
    };
    bool inside = false;
    {
        detail::UpwardScope up;
        const I qx = I(ray.origin[ix]) + d.t_enc * I(ray.direction[ix]);
        const I qy = I(ray.origin[iy]) + d.t_enc * I(ray.direction[iy]);
        inside = inside_filtered(qx, qy, vertices, ix, iy, exact_point);
    }
    if (!inside) return;
    out.verdict = PlanarVerdict::hit;
    out.front_face = d.front;
    if (!full) return;
    const Gmpq& t = exact_t();
    out.t = ExactRoot(t);
    for (int k = 0; k < 3; ++k) out.point[k] = Gmpq(ray.origin[k]) + t * Gmpq(ray.direction[k]);
}

} // namespace

PlanarVerdict classify_polygon(const RayInput& ray, const PlaneInput& plane, const std::vector<Point3>& vertices,
                               Faces faces, Precision precision)
{
    const detail::NearestScope clean; // caller's FTZ/DAZ and rounding mode are not used
    PolygonAnswer out;
    polygon_query(ray, plane, vertices, faces, precision, false, out);
    return out.verdict;
}

PolygonAnswer solve_polygon(const RayInput& ray, const PlaneInput& plane, const std::vector<Point3>& vertices,
                            Faces faces, Precision precision)
{
    const detail::NearestScope clean;
    PolygonAnswer out;
    polygon_query(ray, plane, vertices, faces, precision, true, out);
    return out;
}

} // namespace rayproof::oracle
