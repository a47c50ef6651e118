#include "apps/io/summary_json.hpp"

#include "apps/io/atomic_file.hpp"
#include "apps/io/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace valvefsi::io {

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  return out + "\"";
}

void SummaryJson::put(const std::string& key, Value v) {
  for (auto& [k, old] : entries_)
    if (k == key) {
      old = std::move(v);
      return;
    }
  entries_.emplace_back(key, std::move(v));
}

std::string SummaryJson::text() const {
  struct Render {
    std::string operator()(double d) const {
      if (!std::isfinite(d)) return "null";
      return format_number(d, 17);
    }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return json_quote(s); }
  };
  if (entries_.empty()) return "{}\n";
  std::string out = "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    out += "  " + json_quote(entries_[i].first) + ": " + std::visit(Render{}, entries_[i].second);
    out += i + 1 < entries_.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

void SummaryJson::write(const std::filesystem::path& path) const {
  write_file_atomically(path, text());
}

}  // namespace valvefsi::io
