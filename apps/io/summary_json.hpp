#pragma once
// End-of-run summary: an insertion-ordered map key -> number | integer | bool | string,
// written as pretty JSON (atomically). Doubles keep 17 significant digits; NaN/inf -> null.

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace valvefsi::io {

class SummaryJson {
 public:
  using Value = std::variant<double, std::int64_t, bool, std::string>;

  // Setting an existing key replaces its value in place (order kept).
  void set(const std::string& key, double v) { put(key, Value(v)); }
  void set(const std::string& key, bool v) { put(key, Value(v)); }
  void set(const std::string& key, std::string v) { put(key, Value(std::move(v))); }
  void set(const std::string& key, const char* v) { put(key, Value(std::string(v))); }
  template <std::integral T>
    requires(!std::same_as<T, bool>)
  void set(const std::string& key, T v) {
    put(key, Value(static_cast<std::int64_t>(v)));
  }

  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
  std::string text() const;                          // pretty JSON, trailing newline
  void write(const std::filesystem::path& path) const;  // tmp + rename

 private:
  void put(const std::string& key, Value v);
  std::vector<std::pair<std::string, Value>> entries_;
};

// JSON string literal including the quotes: escapes " \ and control characters.
std::string json_quote(const std::string& s);

}  // namespace valvefsi::io
