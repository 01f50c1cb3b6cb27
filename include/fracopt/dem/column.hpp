#pragma once
/// @file
/// @brief A contiguous, 64-byte aligned array of trivially copyable values whose start is
/// staggered by a per-array offset, so that arrays read together in one loop do not share their
/// address bits below 4 KiB (4K aliasing slowed the update loop fivefold in the experiment of
/// issue 3: large mallocs all start at the same page offset).

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace fracopt::dem {

template <class T>
class Column {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  explicit Column(std::size_t stagger_index = 0) : stagger_((stagger_index * 320) % 4096) {}
  Column(const Column&) = delete;
  Column& operator=(const Column&) = delete;
  Column(Column&& o) noexcept { swap(o); }
  Column& operator=(Column&& o) noexcept {
    swap(o);
    return *this;
  }
  ~Column() { std::free(raw_); }

  std::size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

  /// @brief Resize, keeping the first min(n, size) values; new values are value-initialised.
  void resize(std::size_t n) {
    reserve(n);
    for (std::size_t i = size_; i < n; ++i) data_[i] = T{};
    size_ = n;
  }
  /// @brief Resize to n without initialising new values (the caller has written them, e.g. past
  /// size() after reserve()).
  void resize_for_overwrite(std::size_t n) {
    reserve(n);
    size_ = n;
  }
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    std::size_t cap = capacity_ ? capacity_ : 64;
    while (cap < n) cap *= 2;
    const std::size_t bytes = ((cap * sizeof(T) + stagger_ + 63) / 64) * 64;
    void* raw = std::aligned_alloc(64, bytes);
    if (!raw) throw std::bad_alloc();
    T* d = reinterpret_cast<T*>(static_cast<char*>(raw) + stagger_);
    if (size_) std::memcpy(d, data_, size_ * sizeof(T));
    std::free(raw_);
    raw_ = raw;
    data_ = d;
    capacity_ = cap;
  }
  void push_back(const T& v) {
    if (size_ == capacity_) reserve(size_ + 1);
    data_[size_++] = v;
  }
  void fill(const T& v) {
    for (std::size_t i = 0; i < size_; ++i) data_[i] = v;
  }
  void clear() { size_ = 0; }

 private:
  void swap(Column& o) noexcept {
    std::swap(raw_, o.raw_);
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(capacity_, o.capacity_);
    std::swap(stagger_, o.stagger_);
  }
  void* raw_ = nullptr;
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
  std::size_t stagger_ = 0;
};

}  // namespace fracopt::dem
