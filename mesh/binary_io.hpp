#pragma once
// Raw little helpers for the restart files (checkpoint, mesh snapshot): values and arrays
// written as their bytes with a 64-bit length; reading checks the length before resizing,
// so a corrupt file throws instead of allocating wildly. Same machine, same build: these
// files are for restarting a run, not for exchange.

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace valvefsi::binary_io {

template <class T>
void put(std::ostream& o, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
void get(std::istream& i, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  i.read(reinterpret_cast<char*>(&v), sizeof v);
}

// Any contiguous container with data(), size() and resize(n): std::vector, Eigen::VectorXd,
// std::string.
template <class V>
void put_array(std::ostream& o, const V& v) {
  using T = std::remove_cv_t<std::remove_reference_t<decltype(*v.data())>>;
  put(o, std::int64_t(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}

template <class V>
void get_array(std::istream& i, V& v, std::int64_t max_size = std::int64_t(1) << 32) {
  using T = std::remove_cv_t<std::remove_reference_t<decltype(*v.data())>>;
  std::int64_t n = -1;
  get(i, n);
  if (!i || n < 0 || n > max_size) throw std::runtime_error("bad array size");
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
}

}  // namespace valvefsi::binary_io
