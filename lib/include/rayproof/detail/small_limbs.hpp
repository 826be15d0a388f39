// rayproof/detail/small_limbs.hpp — the limb store of ExactFloat: inline for up to 16 limbs
// (512 bits, enough for the sphere predicates on inputs of similar magnitudes), heap beyond.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>

namespace rayproof::detail {

class SmallLimbs {
public:
    static constexpr std::size_t inline_capacity = 16;

    SmallLimbs() = default;
    SmallLimbs(const SmallLimbs& o) { assign(o.data(), o.size_); }
    SmallLimbs& operator=(const SmallLimbs& o)
    {
        if (this != &o) assign(o.data(), o.size_);
        return *this;
    }
    SmallLimbs(SmallLimbs&& o) noexcept { steal(o); }
    SmallLimbs& operator=(SmallLimbs&& o) noexcept
    {
        if (this != &o) steal(o);
        return *this;
    }

    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    std::uint32_t* data() noexcept { return heap_ ? heap_.get() : inline_; }
    const std::uint32_t* data() const noexcept { return heap_ ? heap_.get() : inline_; }
    std::uint32_t& operator[](std::size_t i) noexcept { return data()[i]; }
    std::uint32_t operator[](std::size_t i) const noexcept { return data()[i]; }
    std::uint32_t back() const noexcept { return data()[size_ - 1]; }
    void pop_back() noexcept { --size_; }

    /// n zero limbs (throws std::bad_alloc beyond the inline capacity if memory is exhausted).
    void assign_zero(std::size_t n)
    {
        reserve(n);
        std::fill_n(data(), n, 0u);
        size_ = n;
    }
    /// `shift` zero limbs followed by src[0..n).
    void assign_shifted(const std::uint32_t* src, std::size_t n, std::size_t shift)
    {
        reserve(n + shift);
        std::fill_n(data(), shift, 0u);
        std::copy_n(src, n, data() + shift);
        size_ = n + shift;
    }
    void assign(const std::uint32_t* src, std::size_t n) { assign_shifted(src, n, 0); }
    /// Removes the first k limbs.
    void drop_front(std::size_t k) noexcept
    {
        std::uint32_t* d = data();
        std::memmove(d, d + k, (size_ - k) * sizeof(std::uint32_t));
        size_ -= k;
    }

private:
    std::uint32_t inline_[inline_capacity] = {};
    std::unique_ptr<std::uint32_t[]> heap_;
    std::size_t size_ = 0, capacity_ = inline_capacity;

    void reserve(std::size_t n)
    {
        if (n <= capacity_) return;
        std::unique_ptr<std::uint32_t[]> h(new std::uint32_t[n]);
        std::copy_n(data(), size_, h.get());
        heap_ = std::move(h);
        capacity_ = n;
    }
    void steal(SmallLimbs& o) noexcept
    {
        if (o.heap_) {
            heap_ = std::move(o.heap_);
            capacity_ = o.capacity_;
        } else {
            heap_.reset();
            capacity_ = inline_capacity;
            std::copy_n(o.inline_, o.size_, inline_);
        }
        size_ = o.size_;
        o.size_ = 0;
        o.capacity_ = inline_capacity;
    }
};

} // namespace rayproof::detail
