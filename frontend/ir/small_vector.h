// A vector of trivially copyable elements that keeps its first N elements inline: an
// instruction's operands and constant components fit without a heap allocation, and a
// compile makes thousands of instructions. The interface is the part of std::vector the
// IR's users need (size, [], iteration, push_back, insert, erase, ==).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <new>
#include <type_traits>

namespace sljit::ir {

template <class T, uint32_t N> class SmallVector {
    static_assert(std::is_trivially_copyable_v<T> && N > 0);

public:
    using value_type = T;
    using size_type = size_t;
    using iterator = T*;
    using const_iterator = const T*;
    using reference = T&;
    using const_reference = const T&;

    SmallVector() = default;
    SmallVector(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
    template <class It>
        requires(!std::is_integral_v<It>)
    SmallVector(It first, It last) {
        assign(first, last);
    }
    SmallVector(const SmallVector& o) {
        if (o.size_ <= N) { // a heap buffer holds at least N elements too
            std::memcpy(inline_, o.data_, sizeof inline_);
            size_ = o.size_;
        } else {
            assign(o.begin(), o.end());
        }
    }
    SmallVector(SmallVector&& o) noexcept { take(o); }
    ~SmallVector() { release(); }

    SmallVector& operator=(const SmallVector& o) {
        if (this != &o) assign(o.begin(), o.end());
        return *this;
    }
    SmallVector& operator=(SmallVector&& o) noexcept {
        if (this != &o) {
            release();
            take(o);
        }
        return *this;
    }
    SmallVector& operator=(std::initializer_list<T> values) {
        assign(values.begin(), values.end());
        return *this;
    }

    template <class It> void assign(It first, It last) {
        size_t n = static_cast<size_t>(std::distance(first, last));
        size_ = 0;
        reserve(n);
        for (T* out = data_; first != last; ++first) *out++ = *first;
        size_ = static_cast<uint32_t>(n);
    }

    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }
    T& operator[](size_t k) { return data_[k]; }
    const T& operator[](size_t k) const { return data_[k]; }
    T& front() { return data_[0]; }
    const T& front() const { return data_[0]; }
    T& back() { return data_[size_ - 1]; }
    const T& back() const { return data_[size_ - 1]; }

    void clear() { size_ = 0; }
    void reserve(size_t n) {
        if (n <= capacity_) return;
        size_t grown = std::max<size_t>(n, size_t{capacity_} * 2);
        T* heap = static_cast<T*>(::operator new(grown * sizeof(T)));
        if (size_) std::memcpy(heap, data_, size_ * sizeof(T));
        release();
        data_ = heap;
        capacity_ = static_cast<uint32_t>(grown);
    }
    void resize(size_t n, const T& fill = T{}) {
        reserve(n);
        for (size_t k = size_; k < n; ++k) data_[k] = fill;
        size_ = static_cast<uint32_t>(n);
    }
    void push_back(const T& v) {
        T copy = v; // v may live in this vector
        reserve(size_ + 1);
        data_[size_++] = copy;
    }
    void pop_back() { --size_; }

    // Inserts [first, last) before pos; returns the position of the first inserted element.
    template <class It> T* insert(const T* pos, It first, It last) {
        size_t at = static_cast<size_t>(pos - data_);
        size_t n = static_cast<size_t>(std::distance(first, last));
        if (n == 0) return data_ + at;
        if (size_ + n > capacity_) {
            // The source may be this vector: copy it out before growing.
            SmallVector grown;
            grown.reserve(size_ + n);
            std::copy(data_, data_ + at, grown.data_);
            std::copy(first, last, grown.data_ + at);
            std::copy(data_ + at, data_ + size_, grown.data_ + at + n);
            grown.size_ = static_cast<uint32_t>(size_ + n);
            *this = std::move(grown);
            return data_ + at;
        }
        std::memmove(data_ + at + n, data_ + at, (size_ - at) * sizeof(T));
        std::copy(first, last, data_ + at);
        size_ += static_cast<uint32_t>(n);
        return data_ + at;
    }
    T* insert(const T* pos, std::initializer_list<T> values) {
        return insert(pos, values.begin(), values.end());
    }
    T* insert(const T* pos, const T& v) {
        T copy = v;
        return insert(pos, &copy, &copy + 1);
    }
    T* erase(const T* first, const T* last) {
        size_t at = static_cast<size_t>(first - data_), n = static_cast<size_t>(last - first);
        std::memmove(data_ + at, data_ + at + n, (size_ - at - n) * sizeof(T));
        size_ -= static_cast<uint32_t>(n);
        return data_ + at;
    }
    T* erase(const T* pos) { return erase(pos, pos + 1); }

    friend bool operator==(const SmallVector& a, const SmallVector& b) {
        return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
    }

private:
    bool is_inline() const { return data_ == inline_; }
    void release() {
        if (!is_inline()) ::operator delete(data_);
        data_ = inline_;
        capacity_ = N;
    }
    // Moves o's elements here (this holds nothing); o is left empty.
    void take(SmallVector& o) {
        if (o.is_inline()) {
            std::memcpy(inline_, o.inline_, sizeof inline_); // fixed size: a few moves
            data_ = inline_;
            capacity_ = N;
        } else {
            data_ = o.data_;
            capacity_ = o.capacity_;
            o.data_ = o.inline_;
            o.capacity_ = N;
        }
        size_ = o.size_;
        o.size_ = 0;
    }

    T* data_ = inline_;
    uint32_t size_ = 0;
    uint32_t capacity_ = N;
    T inline_[N] = {};
};

} // namespace sljit::ir
