// rayproof/csg/combine.hpp — union, intersection and difference of two span lists: the
// recursive-evaluation step of CSG ray tracing (S. D. Roth, "Ray Casting for Modeling Solids",
// CGIP 18, 1982; the lecture: "recursive evaluation for CSG").
#pragma once

#include <cstddef>

#include "rayproof/config.hpp"
#include "rayproof/csg/span.hpp"

namespace rayproof {

/// The set operations of a CSG tree (regularised: the result is the closure of the interior).
enum class CsgOp : unsigned char { union_, intersection, difference };

namespace detail {

RAYPROOF_INLINE constexpr bool csg_inside(CsgOp op, bool a, bool b) noexcept
{
    return op == CsgOp::union_ ? (a || b) : op == CsgOp::intersection ? (a && b) : (a && !b);
}

} // namespace detail

/// out = a `op` b along one line, both inputs well-formed SpanLists (span.hpp), out well-formed.
///
/// A sweep over the span ends in increasing t (Roth 1982): all ends at one t are applied to both
/// operands' states before the result's state is evaluated, so
/// - touching spans merge and zero-length results vanish (regularised sets: a surface shared by
///   two parts of a union is not a surface of the union; two solids touching in one point do not
///   intersect);
/// - **coincident surfaces**: where ends of a and b fall at exactly the same t and the result
///   changes state there, the new end takes its surface from the left operand a if a changed
///   state at t, else from b. A surface of b that bounds a difference a − b has its normal
///   negated (it points out of a − b, into b).
/// Classification is exact for the given span ends (comparisons only, no arithmetic); the
/// accuracy of the ends is that of the primitive routines that produced them. O(|a| + |b|).
template <class T>
inline void combine(const SpanList<T>& a, const SpanList<T>& b, CsgOp op, SpanList<T>& out)
{
    out.clear();
    // Cursor over one list's ends: in, out, in, out, ... in increasing t.
    struct Cursor {
        const SpanList<T>* list;
        std::size_t i = 0; // end index: span i/2, in if even
        bool done() const noexcept { return i >= 2 * list->size(); }
        const SpanEnd<T>& end() const noexcept { return i % 2 == 0 ? (*list)[i / 2].in : (*list)[i / 2].out; }
    };
    Cursor ca{&a}, cb{&b};
    bool in_a = false, in_b = false, in_r = false;
    Span<T> open{};
    while (!ca.done() || !cb.done()) {
        // The next event t: the smaller of the two cursors' ends.
        const T t = ca.done() ? cb.end().t : cb.done() ? ca.end().t : (ca.end().t <= cb.end().t ? ca.end().t : cb.end().t);
        // Apply every end at exactly t, both operands (at most one per operand: lists are separated).
        const SpanEnd<T>* ea = nullptr;
        const SpanEnd<T>* eb = nullptr;
        if (!ca.done() && ca.end().t == t) {
            ea = &ca.end();
            in_a = !in_a;
            ++ca.i;
        }
        if (!cb.done() && cb.end().t == t) {
            eb = &cb.end();
            in_b = !in_b;
            ++cb.i;
        }
        const bool now = detail::csg_inside(op, in_a, in_b);
        if (now == in_r) continue;
        // The result changes state at t: its surface from a if a changed here, else from b.
        SpanEnd<T> e = ea ? *ea : *eb;
        if (!ea && op == CsgOp::difference) e.normal = -e.normal;
        if (now) {
            open.in = e;
        } else {
            open.out = e;
            out.push_back(open);
        }
        in_r = now;
    }
}

} // namespace rayproof
