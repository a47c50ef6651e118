#pragma once
#include <string>

namespace valvefsi::io {
// Escapes & < > " for use inside an XML attribute value.
std::string xml_escape(const std::string& s);
}  // namespace valvefsi::io
