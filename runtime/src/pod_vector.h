// pod_vector.h — a growable array of trivially copyable values kept with malloc/realloc.
// The vertex table and the node arena grow to tens of megabytes by doubling; std::vector moves
// every element into fresh memory (touching both blocks: page faults were a fifth of a
// 20-sphere union), while realloc of a large block remaps its pages without copying them.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>

namespace bspcsg::kernel {

template <class T>
class PodVector {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "PodVector holds plain values");

 public:
  PodVector() = default;
  PodVector(const PodVector&) = delete;
  PodVector& operator=(const PodVector&) = delete;
  ~PodVector() { std::free(data_); }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  T& back() { return data_[size_ - 1]; }
  const T& back() const { return data_[size_ - 1]; }

  void push_back(const T& x) {
    if (size_ == cap_) {
      const T copy = x;  // x may live in this array
      Grow(cap_ ? 2 * cap_ : 64);
      data_[size_++] = copy;
      return;
    }
    data_[size_++] = x;
  }

 private:
  void Grow(size_t cap) {
    void* p = std::realloc(static_cast<void*>(data_), cap * sizeof(T));
    if (!p) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
    cap_ = cap;
  }
  T* data_ = nullptr;
  size_t size_ = 0, cap_ = 0;
};

}  // namespace bspcsg::kernel
