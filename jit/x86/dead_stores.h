// Dead frame stores in straight-line code: a vector store whose slot a later vector store
// overwrites before any instruction reads it is taken out of the Builder (a light's slots
// zeroed for a fresh run and then written, a masked store's old bits merged in a register).
//
// The frame is the running thread's own, so bytes nothing reads before they are written again
// are never observed. Anything may read the frame once control leaves straight-line code (a
// label, jump or branch: the other path), at a call or kernel (they read the frame), and at a
// read the emitter cannot place (gathers, indexed loads, AVX2's lane-by-lane scatter, which
// reads every element back): the emitter then calls read_anywhere(). A value-numbered load
// reads a register, not the frame, and keeps nothing alive.
//
// Only whole vector slots (W lanes at a multiple of the vector size, as the frame lays out
// every slot) are candidates, in a small table indexed by slot: a store or a read is O(1),
// so the compile does not pay per store in flight. Other stores (pointers, a misaligned
// place) are never removed; other reads find the slots they overlap by their alignment.
#pragma once

#include <asmjit/core.h>

#include <cstdint>

namespace sljit::x86 {

class DeadStores {
public:
    explicit DeadStores(uint32_t vec_bytes) : vec_bytes_(vec_bytes) {}

    // `node` just stored frame bytes [offset, offset + bytes): the earlier store of that slot,
    // unread since, is removed from `b`.
    void stored(asmjit::BaseBuilder& b, asmjit::BaseNode* node, int32_t offset, uint32_t bytes) {
        if (bytes != vec_bytes_ || !aligned(offset)) return read(offset, bytes); // partly covers some
        Entry& e = entry(offset);
        if (live(e) && e.offset == offset) {
            b.removeNode(e.node);
            ++removed_;
        }
        e = Entry{offset, generation_, node};
    }
    // An emitted instruction reads frame bytes [offset, offset + bytes).
    void read(int32_t offset, uint32_t bytes) {
        if (bytes == 0) return;
        const int64_t last = int64_t(offset) + bytes - 1;
        for (int64_t slot = floor_slot(offset); slot <= last; slot += vec_bytes_) {
            Entry& e = entry(int32_t(slot));
            if (live(e) && e.offset == slot) e.generation = generation_ - 1;
        }
    }
    // Any frame byte may be read from here on.
    void read_anywhere() { ++generation_; }

    uint32_t removed() const { return removed_; } // stores removed so far

private:
    struct Entry {
        int32_t offset = 0;
        uint32_t generation = 0; // live while it equals generation_
        asmjit::BaseNode* node = nullptr;
    };
    // Slots a region stores before it reads them again; a collision only loses a removal.
    static constexpr uint32_t kEntries = 64;

    bool aligned(int32_t offset) const { return offset >= 0 && uint32_t(offset) % vec_bytes_ == 0; }
    int64_t floor_slot(int32_t offset) const {
        const int64_t v = vec_bytes_;
        return offset >= 0 ? offset / v * v : -((-int64_t(offset) + v - 1) / v) * v;
    }
    Entry& entry(int32_t slot) { return entries_[uint32_t(slot) / vec_bytes_ % kEntries]; }
    bool live(const Entry& e) const { return e.generation == generation_ && e.node; }

    uint32_t vec_bytes_;
    uint32_t generation_ = 1; // entries start at 0: none is live
    uint32_t removed_ = 0;
    Entry entries_[kEntries];
};

} // namespace sljit::x86
