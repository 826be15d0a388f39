// rayproof/detail/exact_float.hpp — exact arithmetic on sums of products of doubles.
//
// ExactFloat holds ±m·2^(32k) with m an arbitrary-precision unsigned integer (base 2^32 limbs)
// and k an integer. Addition, subtraction and multiplication are exact for every finite double
// input, whatever the spread of exponents (subnormals included): no rounding, no overflow, no
// underflow. It is the last stage of rayproof's certified predicates (the "exact fallback"
// behind a floating-point filter, as in Shewchuk, "Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", DCG 1997), written as a plain big-number type instead
// of floating-point expansions so that no exponent range restriction applies. It is slow
// (tens of ns per operation; no allocation below 512-bit magnitudes) and is reached only when
// the filter cannot decide.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "rayproof/detail/small_limbs.hpp"

namespace rayproof::detail {

class ExactFloat {
public:
    ExactFloat() = default;

    /// Exact value of a finite double (behaviour for inf/NaN: treated as zero; callers validate).
    explicit ExactFloat(double x)
    {
        if (!(std::abs(x) <= 1.7976931348623157e308) || x == 0.0) return;
        int be = 0;
        const double frac = std::frexp(std::abs(x), &be); // |x| = frac·2^be, frac in [0.5, 1)
        auto m = static_cast<std::uint64_t>(std::ldexp(frac, 53));
        be -= 53;
        // Split be = 32q + r with 0 <= r < 32, so |x| = (m << r)·2^(32q).
        const int q = be >= 0 ? be / 32 : -((-be + 31) / 32);
        const int r = be - 32 * q;
        neg_ = x < 0;
        exp_ = q;
        // m < 2^53, shifted by r < 32: fits in 85 bits -> three limbs.
        const std::uint64_t lo = m << r;
        const std::uint64_t hi = r == 0 ? 0 : (m >> (64 - r));
        const std::uint32_t limbs[3] = {static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(lo >> 32),
                                        static_cast<std::uint32_t>(hi)};
        mag_.assign(limbs, 3);
        normalize();
    }

    /// -1, 0 or +1.
    int sign() const noexcept { return mag_.empty() ? 0 : (neg_ ? -1 : 1); }

    ExactFloat operator-() const
    {
        ExactFloat r = *this;
        if (!r.mag_.empty()) r.neg_ = !r.neg_;
        return r;
    }

    friend ExactFloat operator+(const ExactFloat& a, const ExactFloat& b) { return add(a, b, false); }
    friend ExactFloat operator-(const ExactFloat& a, const ExactFloat& b) { return add(a, b, true); }

    friend ExactFloat operator*(const ExactFloat& a, const ExactFloat& b)
    {
        ExactFloat r;
        if (a.mag_.empty() || b.mag_.empty()) return r;
        const std::size_t na = a.mag_.size(), nb = b.mag_.size();
        r.mag_.assign_zero(na + nb);
        std::uint32_t* out = r.mag_.data();
        const std::uint32_t* pa = a.mag_.data();
        const std::uint32_t* pb = b.mag_.data();
        for (std::size_t i = 0; i < na; ++i) {
            std::uint64_t carry = 0;
            const std::uint64_t ai = pa[i];
            for (std::size_t j = 0; j < nb; ++j) {
                const std::uint64_t cur = ai * pb[j] + out[i + j] + carry;
                out[i + j] = static_cast<std::uint32_t>(cur);
                carry = cur >> 32;
            }
            out[i + nb] = static_cast<std::uint32_t>(carry);
        }
        r.exp_ = a.exp_ + b.exp_;
        r.neg_ = a.neg_ != b.neg_;
        r.normalize();
        return r;
    }

    /// Nearest-ish value in W with a bound: returns v and sets abs_err so that
    /// |v - value| <= abs_err. From the top three limbs: two roundings (relative u each) plus the
    /// truncated tail (below 2^-64 relative), so abs_err = 3u|v| — plus the smallest subnormal of W
    /// when v is below the normal range; +inf on overflow.
    template <class W>
    W to(W& abs_err) const
    {
        abs_err = W(0);
        if (mag_.empty()) return W(0);
        const std::size_t n = mag_.size();
        W m = 0;
        for (std::size_t k = 0; k < 3 && k < n; ++k) m = m * W(4294967296.0) + W(mag_[n - 1 - k]);
        const int shift = 32 * (exp_ + static_cast<int>(n > 3 ? n - 3 : 0));
        const W v = std::ldexp(m, shift);
        const W mag = std::abs(v);
        if (!(mag <= std::numeric_limits<W>::max())) {
            abs_err = std::numeric_limits<W>::infinity();
        } else {
            abs_err = W(3) * (std::numeric_limits<W>::epsilon() / W(2)) * mag;
            if (mag < std::numeric_limits<W>::min()) abs_err += std::numeric_limits<W>::denorm_min();
        }
        return neg_ ? -v : v;
    }

    /// The value as m·2^e without over- or underflow: returns m (0, or |m| in [0.5, 1)) and sets
    /// e, with |m·2^e - value| <= 3u·|m|·2^e (u the unit roundoff of W; the top three limbs, two
    /// roundings and the truncated tail as in to()). For quantities whose magnitude W cannot hold
    /// (the exact discriminant of a query with subnormal inputs: regression
    /// "certified double: subnormal centre, origin on the surface").
    template <class W>
    W split(int& e) const
    {
        e = 0;
        if (mag_.empty()) return W(0);
        const std::size_t n = mag_.size();
        W m = 0;
        for (std::size_t k = 0; k < 3 && k < n; ++k) m = m * W(4294967296.0) + W(mag_[n - 1 - k]);
        int k = 0;
        const W f = std::frexp(m, &k); // exact: m is a normal number below 2^96
        e = k + 32 * (exp_ + static_cast<int>(n > 3 ? n - 3 : 0));
        return neg_ ? -f : f;
    }

    /// Approximate value (for diagnostics only; may overflow to inf).
    double approx() const
    {
        double err = 0;
        return to<double>(err);
    }

private:
    SmallLimbs mag_; // little-endian limbs; empty means zero; no zero limb at either end
    int exp_ = 0;    // value = ±mag·2^(32·exp_)
    bool neg_ = false;

    void normalize()
    {
        while (!mag_.empty() && mag_.back() == 0) mag_.pop_back();
        std::size_t low = 0;
        while (low < mag_.size() && mag_[low] == 0) ++low;
        if (low > 0) {
            mag_.drop_front(low);
            exp_ += static_cast<int>(low);
        }
        if (mag_.empty()) {
            exp_ = 0;
            neg_ = false;
        }
    }

    // Limb i of x's magnitude aligned to exponent e (x.exp_ >= e): zero below the shift.
    static std::uint32_t limb(const ExactFloat& x, std::size_t shift, std::size_t i) noexcept
    {
        return (i < shift || i - shift >= x.mag_.size()) ? 0u : x.mag_[i - shift];
    }

    static ExactFloat add(const ExactFloat& a, const ExactFloat& b, bool negate_b)
    {
        if (b.mag_.empty()) return a;
        if (a.mag_.empty()) return negate_b ? -b : b;
        const bool bneg = b.neg_ != negate_b;
        const int e = std::min(a.exp_, b.exp_);
        const auto sa = static_cast<std::size_t>(a.exp_ - e), sb = static_cast<std::size_t>(b.exp_ - e);
        const std::size_t n = std::max(a.mag_.size() + sa, b.mag_.size() + sb);
        ExactFloat r;
        r.exp_ = e;
        if (a.neg_ == bneg) {
            // Same signs: add magnitudes.
            r.mag_.assign_zero(n + 1);
            std::uint32_t* out = r.mag_.data();
            std::uint64_t carry = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint64_t cur = std::uint64_t(limb(a, sa, i)) + limb(b, sb, i) + carry;
                out[i] = static_cast<std::uint32_t>(cur);
                carry = cur >> 32;
            }
            out[n] = static_cast<std::uint32_t>(carry);
            r.neg_ = a.neg_;
        } else {
            // Opposite signs: subtract the smaller magnitude from the larger.
            int c = 0;
            for (std::size_t i = n; i-- > 0 && c == 0;) {
                const std::uint32_t x = limb(a, sa, i), y = limb(b, sb, i);
                if (x != y) c = x < y ? -1 : 1;
            }
            if (c == 0) return ExactFloat{};
            const bool a_larger = c > 0;
            const ExactFloat& big = a_larger ? a : b;
            const ExactFloat& small = a_larger ? b : a;
            const std::size_t s_big = a_larger ? sa : sb, s_small = a_larger ? sb : sa;
            r.mag_.assign_zero(n);
            std::uint32_t* out = r.mag_.data();
            std::int64_t borrow = 0;
            for (std::size_t i = 0; i < n; ++i) {
                std::int64_t cur = std::int64_t(limb(big, s_big, i)) - std::int64_t(limb(small, s_small, i)) - borrow;
                borrow = cur < 0 ? 1 : 0;
                if (cur < 0) cur += std::int64_t(1) << 32;
                out[i] = static_cast<std::uint32_t>(cur);
            }
            r.neg_ = a_larger ? a.neg_ : bneg;
        }
        r.normalize();
        return r;
    }
};

} // namespace rayproof::detail
