// fuzz/fuzz_input.hpp — what every differential fuzz target shares: the byte reader (raw IEEE
// patterns, structured m·2^e values, small dyadics at a common scale), ULP nudges and the
// finiteness test of a reported value.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <rayproof/detail/float_bounds.hpp>

namespace rayproof::fuzz {

/// Reads the fuzzer's bytes; past the end every byte is 0 (short inputs are zero-padded).
class Reader {
public:
    Reader(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
    /// sizeof(T) bytes as an IEEE bit pattern (first byte lowest): NaNs, infinities, subnormals.
    /// Assembled in an integer of T's size (a byte-array loop trips a false GCC 12
    /// -Wstringop-overflow once inlined from this header).
    template <class T>
    T raw()
    {
        using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
        static_assert(sizeof(Bits) == sizeof(T), "raw() reads float or double");
        Bits bits = 0;
        for (std::size_t k = 0; k < sizeof(T); ++k) bits |= Bits(u8()) << (8 * k);
        T v;
        std::memcpy(&v, &bits, sizeof(T));
        return v;
    }
    /// m·2^e from an (int16 m, int8 e) triple: exact ties, tangencies, ±0 that random bits miss.
    double structured()
    {
        const auto m = static_cast<std::int16_t>(std::uint16_t(u8()) | std::uint16_t(u8()) << 8);
        const auto e = static_cast<std::int8_t>(u8());
        return std::ldexp(double(m), e);
    }
    /// A small dyadic m·2^(e+scale): int8 m, e in [-4, 3] (exact in T for the scales of scale<T>()).
    double small(int scale)
    {
        const auto m = static_cast<std::int8_t>(u8());
        const int e = int(u8() % 8) - 4;
        return std::ldexp(double(m), e + scale);
    }
    /// The common scale exponent E: in [-64, 63] for float, [-512, 508] for double (so that
    /// exactly aimed double cases reach the wide and exact paths of over- and underflowing
    /// products too).
    template <class T>
    int scale()
    {
        const int b = static_cast<std::int8_t>(u8());
        return std::is_same_v<T, float> ? b / 2 : b * 4;
    }

private:
    const std::uint8_t* d_;
    std::size_t n_, i_ = 0;
};

/// x moved one ULP up (bits == 1) or down (bits == 2), else x.
template <class T>
T nudge(T x, unsigned bits)
{
    if (bits == 1) return detail::next_up(x);
    if (bits == 2) return detail::next_down(x);
    return x;
}

/// Neither NaN nor infinite.
template <class T>
bool finite(T x)
{
    return std::abs(x) <= std::numeric_limits<T>::max();
}

/// One ULP of T at |x| (the spacing above |x|), as the conformance runner's ulp_at.
template <class T>
double ulp_at(T x)
{
    const T a = std::abs(x);
    return double(std::nextafter(a, std::numeric_limits<T>::infinity())) - double(a);
}

} // namespace rayproof::fuzz
