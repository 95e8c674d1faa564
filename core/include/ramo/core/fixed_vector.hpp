#pragma once
/// FixedVector<T, N>: up to N elements stored in place, never the heap (ETL's vector<T, N>).
///
/// For the sets whose size is known only at run time but bounded at compile time (hull
/// spheres, point-set vertices, nonlinear bounds): one object instead of a `std::array`
/// and a hand-kept count. push_back() refuses an element when full (returns false, the
/// vector unchanged) instead of writing past the end. Elements [size(), N) are slots
/// holding a value-initialised or earlier value and are never visible through the
/// interface. T must be default-constructible and copy-assignable.

#include <array>
#include <cassert>
#include <cstddef>

namespace ramo {

template <class T, std::size_t N>
class FixedVector {
 public:
  static_assert(N >= 1, "a FixedVector holds at least one element");
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;
  static constexpr std::size_t kCapacity = N;

  [[nodiscard]] static constexpr std::size_t capacity() { return N; }
  [[nodiscard]] constexpr std::size_t size() const { return size_; }
  [[nodiscard]] constexpr bool empty() const { return size_ == 0; }
  [[nodiscard]] constexpr bool full() const { return size_ == N; }

  /// Appends `value`; false, and nothing changed, when the vector is full.
  [[nodiscard]] constexpr bool push_back(const T& value) {
    if (size_ == N) return false;
    data_[size_++] = value;
    return true;
  }
  constexpr void clear() { size_ = 0; }

  /// Element i; i < size() (checked by assert in debug builds only).
  [[nodiscard]] constexpr T& operator[](std::size_t i) {
    assert(i < size_);
    return data_[i];
  }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }

  [[nodiscard]] constexpr T* data() { return data_.data(); }
  [[nodiscard]] constexpr const T* data() const { return data_.data(); }
  [[nodiscard]] constexpr iterator begin() { return data_.data(); }
  [[nodiscard]] constexpr iterator end() { return data_.data() + size_; }
  [[nodiscard]] constexpr const_iterator begin() const { return data_.data(); }
  [[nodiscard]] constexpr const_iterator end() const { return data_.data() + size_; }

 private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

}  // namespace ramo
