// flat_map.h — an open-addressing hash map from 64-bit keys (directed edges a << 32 | b) to
// small trivially copyable values. Mesh import keeps three edge maps per mesh; as node-based
// std::unordered_maps they cost one allocation per edge (a tenth of importing a 26k-triangle
// mesh). Linear probing, at most half full; the key ~0 is reserved as "empty".
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace bspcsg::kernel {

template <class V>
class FlatMap64 {
  static_assert(std::is_trivially_copyable_v<V>);

 public:
  static constexpr uint64_t kEmpty = ~uint64_t(0);

  explicit FlatMap64(size_t expected = 0) { Reserve(expected); }

  void Reserve(size_t n) {
    size_t want = 16;
    while (want < 2 * n) want *= 2;
    if (want > keys_.size()) Rehash(want);
  }
  void Clear() {
    std::fill(keys_.begin(), keys_.end(), kEmpty);
    size_ = 0;
  }
  size_t Size() const { return size_; }

  V* Find(uint64_t key) {
    for (size_t i = Slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return &vals_[i];
      if (keys_[i] == kEmpty) return nullptr;
    }
  }
  const V* Find(uint64_t key) const { return const_cast<FlatMap64*>(this)->Find(key); }
  bool Contains(uint64_t key) const { return Find(key) != nullptr; }
  // The value for key, value-initialised when new.
  V& operator[](uint64_t key) {
    bool added;
    return *Emplace(key, V{}, &added);
  }
  // Inserts (key, v) unless key is present; returns the stored value either way.
  V* Emplace(uint64_t key, const V& v, bool* added) {
    if (2 * (size_ + 1) > keys_.size()) Rehash(keys_.size() * 2);
    size_t i = Slot(key);
    for (; keys_[i] != kEmpty; i = (i + 1) & mask_)
      if (keys_[i] == key) {
        *added = false;
        return &vals_[i];
      }
    keys_[i] = key;
    vals_[i] = v;
    ++size_;
    *added = true;
    return &vals_[i];
  }
  template <class F>
  void ForEach(F&& f) const {
    for (size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != kEmpty) f(keys_[i], vals_[i]);
  }

 private:
  size_t Slot(uint64_t key) const {
    uint64_t h = key * 0x9E3779B97F4A7C15ull;
    return size_t(h ^ (h >> 29)) & mask_;
  }
  void Rehash(size_t n) {
    std::vector<uint64_t> keys(n, kEmpty);
    std::vector<V> vals(n);
    size_t mask = n - 1;
    for (size_t j = 0; j < keys_.size(); ++j) {
      if (keys_[j] == kEmpty) continue;
      uint64_t h = keys_[j] * 0x9E3779B97F4A7C15ull;
      size_t i = size_t(h ^ (h >> 29)) & mask;
      while (keys[i] != kEmpty) i = (i + 1) & mask;
      keys[i] = keys_[j];
      vals[i] = vals_[j];
    }
    keys_ = std::move(keys);
    vals_ = std::move(vals);
    mask_ = mask;
  }

  std::vector<uint64_t> keys_;
  std::vector<V> vals_;
  size_t mask_ = 0;
  size_t size_ = 0;
};

}  // namespace bspcsg::kernel
