// small_vec.h — a vector of trivially copyable values with N elements of inline storage.
// Boundary polygons are mostly triangles and quads cut a few times: with their vertex and edge
// lists inline, splitting and moving them allocates nothing (the heap held ~10 % of the run).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace bspcsg::kernel {

template <class T, size_t N>
class SmallVec {
  static_assert(std::is_trivially_copyable_v<T>, "SmallVec holds plain values");

 public:
  SmallVec() = default;
  SmallVec(std::initializer_list<T> init) { Assign(init.begin(), init.size()); }
  SmallVec(const SmallVec& o) {
    if (o.heap_) {
      Assign(o.heap_, o.size_);
    } else {  // the whole inline buffer: a fixed-size copy, inlined (no library call)
      std::memcpy(inline_, o.inline_, sizeof(inline_));
      size_ = o.size_;
    }
  }
  SmallVec(SmallVec&& o) noexcept { Steal(o); }
  explicit SmallVec(size_t n) { resize(n); }
  ~SmallVec() { Release(); }
  SmallVec& operator=(const SmallVec& o) {
    if (this != &o) Assign(o.data(), o.size_);
    return *this;
  }
  SmallVec& operator=(SmallVec&& o) noexcept {
    if (this != &o) {
      Release();
      Steal(o);
    }
    return *this;
  }
  SmallVec& operator=(std::initializer_list<T> init) {
    Assign(init.begin(), init.size());
    return *this;
  }
  SmallVec& operator=(const std::vector<T>& o) {
    Assign(o.data(), o.size());
    return *this;
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* data() { return heap_ ? heap_ : inline_; }
  const T* data() const { return heap_ ? heap_ : inline_; }
  T& operator[](size_t i) { return data()[i]; }
  const T& operator[](size_t i) const { return data()[i]; }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  T& front() { return data()[0]; }
  T& back() { return data()[size_ - 1]; }
  const T& front() const { return data()[0]; }
  const T& back() const { return data()[size_ - 1]; }

  void reserve(size_t n) {
    if (n <= cap_) return;
    size_t cap = cap_ * 2 > n ? cap_ * 2 : n;
    T* p = static_cast<T*>(std::malloc(cap * sizeof(T)));
    if (!p) throw std::bad_alloc();
    std::memcpy(p, data(), size_ * sizeof(T));
    if (heap_) std::free(heap_);
    heap_ = p;
    cap_ = cap;
  }
  void push_back(const T& x) {
    if (size_ == cap_) {
      T copy = x;  // x may live in this vector
      reserve(size_ + 1);
      data()[size_++] = copy;
      return;
    }
    data()[size_++] = x;
  }
  void pop_back() { --size_; }
  void clear() { size_ = 0; }
  void resize(size_t n) {
    reserve(n);
    for (size_t i = size_; i < n; ++i) data()[i] = T();
    size_ = n;
  }
  void assign(const T* first, const T* last) { Assign(first, size_t(last - first)); }
  void swap(SmallVec& o) noexcept {
    SmallVec t(std::move(o));
    o = std::move(*this);
    *this = std::move(t);
  }
  bool operator==(const SmallVec& o) const {
    return size_ == o.size_ && std::memcmp(data(), o.data(), size_ * sizeof(T)) == 0;
  }

 private:
  void Assign(const T* src, size_t n) {
    clear();
    reserve(n);
    if (n) std::memmove(data(), src, n * sizeof(T));
    size_ = n;
  }
  void Release() {
    if (heap_) std::free(heap_);
    heap_ = nullptr;
    cap_ = N;
    size_ = 0;
  }
  void Steal(SmallVec& o) {
    size_ = o.size_;
    if (o.heap_) {
      heap_ = o.heap_;
      cap_ = o.cap_;
      o.heap_ = nullptr;
      o.cap_ = N;
    } else {
      std::memcpy(inline_, o.inline_, sizeof(inline_));  // fixed size: inlined
    }
    o.size_ = 0;
  }

  T* heap_ = nullptr;
  uint32_t size_ = 0;
  uint32_t cap_ = N;
  T inline_[N];
};

}  // namespace bspcsg::kernel
