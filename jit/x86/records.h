// A growing array of trivially copyable records for the register allocator's per-function
// tables: make room once per instruction, then append without a capacity check per
// element (std::vector's emplace_back stayed an out-of-line call in the allocator's scan,
// about 20 instructions per element). Grows by doubling; clear() keeps the memory.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <utility>

namespace sljit::x86 {

template <class T>
class Records {
    static_assert(std::is_trivially_copyable_v<T>);

public:
    uint32_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    void clear() { size_ = 0; }
    T& operator[](uint32_t i) { return data_[i]; }
    const T& operator[](uint32_t i) const { return data_[i]; }
    T* begin() { return data_.get(); }
    T* end() { return data_.get() + size_; }
    const T* begin() const { return data_.get(); }
    const T* end() const { return data_.get() + size_; }

    // Room for `n` more records without growing.
    void reserve_more(uint32_t n) {
        if (size_ + n > capacity_) grow(size_ + n);
    }
    // Appends after reserve_more made room.
    T& push(const T& t) { return data_[size_++] = t; }
    // Or writes up to `n` records at the end in place (a plain pointer: the compiler need not
    // reload the table after each byte stored), then counts the `written` of them in.
    T* room(uint32_t n) {
        reserve_more(n);
        return data_.get() + size_;
    }
    void added(uint32_t written) { size_ += written; }
    void swap(Records& other) noexcept {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        std::swap(capacity_, other.capacity_);
    }

private:
    void grow(uint32_t need) {
        const uint32_t capacity = std::max(need, capacity_ * 2 + 64);
        std::unique_ptr<T[]> data(new T[capacity]);
        if (size_) std::memcpy(static_cast<void*>(data.get()), data_.get(), sizeof(T) * size_);
        data_ = std::move(data);
        capacity_ = capacity;
    }

    std::unique_ptr<T[]> data_;
    uint32_t size_ = 0, capacity_ = 0;
};

} // namespace sljit::x86
