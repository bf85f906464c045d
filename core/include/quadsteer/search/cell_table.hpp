// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// The closed set and best-cost table of the search, keyed on the discretized state (ix, iy, iθ, m):
// an open-addressing hash table, so memory follows the cells the search touches, not the map size.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace quadsteer {

class CellTable {
 public:
  struct Entry {
    std::uint64_t key = kEmpty;
    double best_g = std::numeric_limits<double>::infinity();
    bool closed = false;
  };

  explicit CellTable(std::size_t expected = 1 << 11) { slots_.resize(round_up(expected * 2)); }

  /// The entry for `key`, created (open, g = +inf) if absent. The reference is valid until the next call.
  Entry& at(std::uint64_t key) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    Entry& e = slots_[find_slot(slots_, key)];
    if (e.key == kEmpty) {
      e.key = key;
      ++size_;
    }
    return e;
  }

  /// The entry for `key`, or nullptr when the search never reached that cell (nothing is inserted).
  const Entry* find(std::uint64_t key) const {
    const Entry& e = slots_[find_slot(slots_, key)];
    return e.key == kEmpty ? nullptr : &e;
  }
  Entry* find(std::uint64_t key) {
    Entry& e = slots_[find_slot(slots_, key)];
    return e.key == kEmpty ? nullptr : &e;
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static std::size_t round_up(std::size_t n) {
    std::size_t p = 64;
    while (p < n) p <<= 1;
    return p;
  }
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  static std::size_t find_slot(const std::vector<Entry>& slots, std::uint64_t key) {
    const std::size_t mask = slots.size() - 1;
    std::size_t i = hash(key) & mask;
    while (slots[i].key != kEmpty && slots[i].key != key) i = (i + 1) & mask;
    return i;
  }
  void grow() {
    std::vector<Entry> bigger(slots_.size() * 2);
    for (const Entry& e : slots_)
      if (e.key != kEmpty) bigger[find_slot(bigger, e.key)] = e;
    slots_.swap(bigger);
  }

  std::vector<Entry> slots_;
  std::size_t size_ = 0;
};

}  // namespace quadsteer
