// rayproof/csg/span.hpp — where a ray is inside a solid: sorted, disjoint parameter intervals
// with the surface (normal, primitive) at each end. The currency of CSG evaluation.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "rayproof/hit.hpp"
#include "rayproof/vec.hpp"

namespace rayproof {

/// One end of a span: the ray parameter and the surface there — its unit normal pointing out of
/// the solid the span belongs to, and the primitive (leaf index of the CSG tree) that produced it.
template <class T>
struct SpanEnd {
    T t = std::numeric_limits<T>::quiet_NaN();
    Vec3<T> normal{};
    std::uint32_t primitive = no_primitive;
};

/// The closed parameter interval [in.t, out.t] of the ray's LINE inside a solid (in.t <= out.t,
/// both finite or ±inf for unbounded solids). Spans are never clipped to the ray's
/// (t_min, t_max]: CSG needs the whole line to know whether t_min lies inside.
template <class T>
struct Span {
    SpanEnd<T> in, out;
};

/// A solid's spans along a line: sorted by t, pairwise disjoint and separated (out.t of one <
/// in.t of the next: touching spans are merged, a regularised set), no zero-length span, no NaN
/// endpoint. Every producer in rayproof/csg keeps this invariant; is_well_formed() checks it.
template <class T>
using SpanList = std::vector<Span<T>>;

/// Whether the list satisfies the SpanList invariant (for tests, fuzzing and debugging).
template <class T>
inline bool is_well_formed(const SpanList<T>& s) noexcept
{
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!(s[i].in.t < s[i].out.t)) return false; // NaN, inverted or zero length
        if (i > 0 && !(s[i - 1].out.t < s[i].in.t)) return false;
    }
    return true;
}

/// The first surface point of the spans in (t_min, t_max]: the first span end t with
/// t_min < t <= t_max (an entry, or — when t_min lies inside a span — that span's exit). The
/// Hit's normal points out of the solid (not flipped toward the ray), primitive is the leaf that
/// produced the surface. Nothing if no end lies in the interval.
template <class T>
inline std::optional<Hit<T>> first_surface(const SpanList<T>& spans, T t_min, T t_max) noexcept
{
    const T big = std::numeric_limits<T>::max();
    const T hi = t_max > big ? big : t_max;
    for (const Span<T>& s : spans)
        for (const SpanEnd<T>* e : {&s.in, &s.out}) {
            if (e->t > t_min && e->t <= hi) {
                Hit<T> h;
                h.t = e->t;
                h.normal = e->normal;
                h.primitive = e->primitive;
                return h;
            }
            if (e->t > hi) return std::nullopt; // sorted: nothing later can qualify
        }
    return std::nullopt;
}

} // namespace rayproof
