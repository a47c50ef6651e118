#pragma once
// cases/KEYS.md, the reference of every case key, generated from the key declarations that
// the reader and to_toml use (apps/case/*_keys.cpp), so that the three cannot drift apart.
// Regenerate the file with build/apps/case/valvefsi_keys > cases/KEYS.md; the test
// KeysMd.IsWhatTheDeclarationsGenerate fails while it differs.

#include <string>

namespace valvefsi::cases {

// The text of cases/KEYS.md (Markdown, UTF-8).
std::string keys_markdown();

}  // namespace valvefsi::cases
