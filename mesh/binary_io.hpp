#pragma once
// Raw little helpers for the restart files (checkpoint, mesh snapshot): values and arrays
// written as their bytes with a 64-bit length; reading checks the length against the bytes
// left before resizing, so a corrupt file throws instead of allocating wildly. Same machine,
// same build: these files are for restarting a run, not for exchange.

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

// The bytes left to read in `i` (a file or a string stream); 0 if it has failed.
inline std::int64_t remaining(std::istream& i) {
  const std::istream::pos_type here = i.tellg();
  if (here < 0) return 0;
  i.seekg(0, std::ios::end);
  const std::istream::pos_type end = i.tellg();
  i.seekg(here);
  return end < here ? 0 : std::int64_t(end - here);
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
  // The length is checked against what is left before resizing: a damaged length of 2^29
  // cells would otherwise zero-fill 12 GB (the resize value-initialises them).
  if (!i || n < 0 || n > max_size || n > remaining(i) / std::int64_t(sizeof(T)))
    throw std::runtime_error("bad array size");
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
}

}  // namespace valvefsi::binary_io
