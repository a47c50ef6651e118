#pragma once
// cases/valvefsi-case.schema.json, a JSON Schema (draft-07) of every case key, generated from
// the same declarations as cases/KEYS.md (apps/case/*_keys.cpp), so that a TOML editor with
// schema support (taplo, Even Better TOML) completes keys and flags unknown ones, wrong types,
// values out of range and misspelt choices while a case is written. Regenerate it with
//   build/apps/case/valvefsi_keys --schema > cases/valvefsi-case.schema.json
// The schema says what one key alone can say; rules between keys (a table that only applies
// to one mesh source, a key required only with another) stay with the reader.

#include <string>

namespace valvefsi::cases {

// The text of cases/valvefsi-case.schema.json (UTF-8, one key per line, stable order).
std::string keys_schema_json();

}  // namespace valvefsi::cases
