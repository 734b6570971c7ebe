// The faces at each edge of a FaceSet: a flat open-addressing table keyed by
// the canonical edge (smaller, larger index), each slot holding the first two
// face ids inline (every edge of a manifold surface has at most two faces) and
// any further ones in a side list. 20 bytes a slot, at most 3/4 of the slots
// used, no allocation per edge.
//
// Contract: ids(a, b) lists the face ids added at the edge ab and not yet
// removed, in the order they were added; remove_last(a, b) undoes the last
// add(a, b, id). Point indices and face ids must fit in 32 bits. The view a
// lookup returns is valid until the next add or remove_last.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace sdg {

// A read-only range of face ids (converts to std::size_t on use).
class FaceIdRange {
 public:
  FaceIdRange() = default;
  FaceIdRange(const std::uint32_t* begin, const std::uint32_t* end) : begin_(begin), end_(end) {}
  const std::uint32_t* begin() const { return begin_; }
  const std::uint32_t* end() const { return end_; }
  std::size_t size() const { return std::size_t(end_ - begin_); }
  bool empty() const { return begin_ == end_; }
  std::size_t front() const { return *begin_; }
  std::size_t operator[](std::size_t k) const { return begin_[k]; }

 private:
  const std::uint32_t* begin_ = nullptr;
  const std::uint32_t* end_ = nullptr;
};

class EdgeFaceTable {
 public:
  FaceIdRange ids(std::size_t a, std::size_t b) const {
    if (a >= kNone || b >= kNone || slots_.empty()) return {};
    const std::uint64_t key = key_of(a, b);
    for (std::size_t i = home(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key() == kEmpty) return {};
      if (s.key() == key) return range(s);
    }
  }

  void add(std::size_t a, std::size_t b, std::size_t id) {
    if (a >= kNone || b >= kNone || id >= kNone) throw std::length_error("EdgeFaceTable: index beyond 32 bits");
    if (4 * (used_ + 1) > 3 * slots_.size()) grow();  // load factor at most 3/4
    const std::uint64_t key = key_of(a, b);
    std::size_t i = home(key);
    while (slots_[i].key() != kEmpty && slots_[i].key() != key) i = (i + 1) & mask_;
    Slot& s = slots_[i];
    if (s.key() == kEmpty) {
      s.set_key(key);
      s.count = 0;
      ++used_;
    }
    if (s.count < 2) {
      s.inline_ids[s.count] = std::uint32_t(id);
    } else {
      if (s.count == 2) {  // move to a side list
        std::uint32_t spill;
        if (free_spills_.empty()) {
          spill = std::uint32_t(spills_.size());
          spills_.emplace_back();
        } else {
          spill = free_spills_.back();
          free_spills_.pop_back();
        }
        spills_[spill].assign(s.inline_ids, s.inline_ids + 2);
        s.inline_ids[0] = spill;
      }
      spills_[s.inline_ids[0]].push_back(std::uint32_t(id));
    }
    ++s.count;
  }

  // Room for `edges` edges without growing (the load factor stays at most 3/4).
  void reserve(std::size_t edges) {
    std::size_t capacity = slots_.empty() ? 16 : slots_.size();
    while (3 * capacity < 4 * edges) capacity *= 2;
    if (capacity > slots_.size()) rehash(capacity);
  }

  void remove_last(std::size_t a, std::size_t b) {
    const std::uint64_t key = key_of(a, b);
    std::size_t i = home(key);
    while (slots_[i].key() != key) i = (i + 1) & mask_;
    Slot& s = slots_[i];
    if (s.count > 2) {
      std::vector<std::uint32_t>& spill = spills_[s.inline_ids[0]];
      spill.pop_back();
      if (s.count == 3) {  // back inline
        const std::uint32_t index = s.inline_ids[0];
        s.inline_ids[0] = spill[0];
        s.inline_ids[1] = spill[1];
        spill.clear();
        free_spills_.push_back(index);
      }
    }
    if (--s.count == 0) erase_slot(i);
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static constexpr std::size_t kNone = std::size_t(0xFFFFFFFFu);
  struct Slot {  // the key in two 32-bit halves: 20 bytes, no padding
    std::uint32_t key_hi = std::uint32_t(kEmpty >> 32), key_lo = std::uint32_t(kEmpty);
    std::uint32_t count = 0;
    std::uint32_t inline_ids[2] = {0, 0};  // the ids, or [0] = side list when count > 2
    std::uint64_t key() const { return (std::uint64_t(key_hi) << 32) | key_lo; }
    void set_key(std::uint64_t k) { key_hi = std::uint32_t(k >> 32), key_lo = std::uint32_t(k); }
  };
  static_assert(sizeof(Slot) == 20, "EdgeFaceTable: a slot of five 32-bit words");

  static std::uint64_t key_of(std::size_t a, std::size_t b) {
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
  }
  std::size_t home(std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  FaceIdRange range(const Slot& s) const {
    if (s.count <= 2) return {s.inline_ids, s.inline_ids + s.count};
    const std::vector<std::uint32_t>& spill = spills_[s.inline_ids[0]];
    return {spill.data(), spill.data() + spill.size()};
  }

  void grow() { rehash(slots_.empty() ? 16 : 2 * slots_.size()); }

  void rehash(std::size_t capacity) {  // a power of two, at least 4/3 of used_
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    for (const Slot& s : old) {
      if (s.key() == kEmpty) continue;
      std::size_t i = home(s.key());
      while (slots_[i].key() != kEmpty) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  // Linear probing's backward-shift deletion: no tombstones, every key stays
  // reachable from its home slot without crossing an empty slot.
  void erase_slot(std::size_t hole) {
    --used_;
    for (std::size_t j = (hole + 1) & mask_; slots_[j].key() != kEmpty; j = (j + 1) & mask_) {
      const std::size_t h = home(slots_[j].key());
      // Move slot j into the hole when its home is not cyclically in (hole, j].
      const bool stays = hole < j ? (hole < h && h <= j) : (hole < h || h <= j);
      if (!stays) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole] = Slot{};
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, used_ = 0;
  int shift_ = 64;
  std::vector<std::vector<std::uint32_t>> spills_;
  std::vector<std::uint32_t> free_spills_;
};

}  // namespace sdg
