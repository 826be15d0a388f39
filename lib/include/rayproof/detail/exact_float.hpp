// rayproof/detail/exact_float.hpp — exact arithmetic on sums of products of doubles.
//
// ExactFloat holds ±m·2^(32k) with m an arbitrary-precision unsigned integer (base 2^32 limbs)
// and k an integer. Addition, subtraction and multiplication are exact for every finite double
// input, whatever the spread of exponents (subnormals included): no rounding, no overflow, no
// underflow. It is the last stage of rayproof's certified predicates (the "exact fallback"
// behind a floating-point filter, as in Shewchuk, "Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", DCG 1997), written as a plain big-number type instead
// of floating-point expansions so that no exponent range restriction applies. It is slow
// (hundreds of ns per operation) and is reached only when the filter cannot decide.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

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
        int q = be >= 0 ? be / 32 : -((-be + 31) / 32);
        const int r = be - 32 * q;
        neg_ = x < 0;
        exp_ = q;
        // m < 2^53, shifted by r < 32: fits in 85 bits -> three limbs.
        const std::uint64_t lo = m << r;
        const std::uint64_t hi = r == 0 ? 0 : (m >> (64 - r));
        mag_ = {static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(lo >> 32),
                static_cast<std::uint32_t>(hi)};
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
        r.mag_.assign(a.mag_.size() + b.mag_.size(), 0);
        for (std::size_t i = 0; i < a.mag_.size(); ++i) {
            std::uint64_t carry = 0;
            const std::uint64_t ai = a.mag_[i];
            for (std::size_t j = 0; j < b.mag_.size(); ++j) {
                const std::uint64_t cur = ai * b.mag_[j] + r.mag_[i + j] + carry;
                r.mag_[i + j] = static_cast<std::uint32_t>(cur);
                carry = cur >> 32;
            }
            r.mag_[i + b.mag_.size()] = static_cast<std::uint32_t>(carry);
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

    /// Approximate value (for diagnostics only; may overflow to inf).
    double approx() const
    {
        double v = 0;
        for (std::size_t i = mag_.size(); i-- > 0;) v = v * 4294967296.0 + mag_[i];
        v = std::ldexp(v, 32 * exp_);
        return neg_ ? -v : v;
    }

private:
    std::vector<std::uint32_t> mag_; // little-endian limbs; empty means zero
    int exp_ = 0;                    // value = ±mag·2^(32·exp_)
    bool neg_ = false;

    void normalize()
    {
        while (!mag_.empty() && mag_.back() == 0) mag_.pop_back();
        std::size_t low = 0;
        while (low < mag_.size() && mag_[low] == 0) ++low;
        if (low > 0) {
            mag_.erase(mag_.begin(), mag_.begin() + static_cast<std::ptrdiff_t>(low));
            exp_ += static_cast<int>(low);
        }
        if (mag_.empty()) {
            exp_ = 0;
            neg_ = false;
        }
    }

    // Magnitude of x shifted left by `limbs` whole limbs.
    static std::vector<std::uint32_t> shifted(const ExactFloat& x, int limbs)
    {
        std::vector<std::uint32_t> m(static_cast<std::size_t>(limbs), 0);
        m.insert(m.end(), x.mag_.begin(), x.mag_.end());
        return m;
    }

    static int compare_mag(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
    {
        std::size_t na = a.size(), nb = b.size();
        while (na > 0 && a[na - 1] == 0) --na;
        while (nb > 0 && b[nb - 1] == 0) --nb;
        if (na != nb) return na < nb ? -1 : 1;
        for (std::size_t i = na; i-- > 0;)
            if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
        return 0;
    }

    static ExactFloat add(const ExactFloat& a, const ExactFloat& b, bool negate_b)
    {
        if (b.mag_.empty()) return a;
        if (a.mag_.empty()) return negate_b ? -b : b;
        const bool bneg = b.neg_ != negate_b;
        const int e = std::min(a.exp_, b.exp_);
        std::vector<std::uint32_t> ma = shifted(a, a.exp_ - e);
        std::vector<std::uint32_t> mb = shifted(b, b.exp_ - e);
        ExactFloat r;
        r.exp_ = e;
        if (a.neg_ == bneg) {
            // Same signs: add magnitudes.
            if (ma.size() < mb.size()) std::swap(ma, mb);
            r.mag_.assign(ma.size() + 1, 0);
            std::uint64_t carry = 0;
            for (std::size_t i = 0; i < ma.size(); ++i) {
                const std::uint64_t cur = std::uint64_t(ma[i]) + (i < mb.size() ? mb[i] : 0u) + carry;
                r.mag_[i] = static_cast<std::uint32_t>(cur);
                carry = cur >> 32;
            }
            r.mag_[ma.size()] = static_cast<std::uint32_t>(carry);
            r.neg_ = a.neg_;
        } else {
            // Opposite signs: subtract the smaller magnitude from the larger.
            const int c = compare_mag(ma, mb);
            if (c == 0) return ExactFloat{};
            const bool a_larger = c > 0;
            const auto& big = a_larger ? ma : mb;
            const auto& small = a_larger ? mb : ma;
            r.mag_.assign(big.size(), 0);
            std::int64_t borrow = 0;
            for (std::size_t i = 0; i < big.size(); ++i) {
                std::int64_t cur = std::int64_t(big[i]) - (i < small.size() ? std::int64_t(small[i]) : 0) - borrow;
                borrow = cur < 0 ? 1 : 0;
                if (cur < 0) cur += std::int64_t(1) << 32;
                r.mag_[i] = static_cast<std::uint32_t>(cur);
            }
            r.neg_ = a_larger ? a.neg_ : bneg;
        }
        r.normalize();
        return r;
    }
};

} // namespace rayproof::detail
