// cases/KEYS.md against the key declarations it is generated from (apps/case/keys_doc.hpp),
// and the shipped cases against the page: a key changed in code cannot leave its
// documentation behind, and every key a shipped case uses has its row.
#include "apps/case/keys_doc.hpp"
#include "apps/case/keys_schema.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = VALVEFSI_SOURCE_DIR;
const fs::path kKeysMd = kSource / "cases" / "KEYS.md";
const fs::path kSchema = kSource / "cases" / "valvefsi-case.schema.json";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The cells of a Markdown table row "| a | b |" (escaped bars "\|" stay inside a cell).
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      cells.push_back(cell.size() >= 2 ? cell.substr(1, cell.size() - 2) : cell);
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}

// The keys with a row in each section of the page: "boundary.NAME" -> {"type", ...}.
std::map<std::string, std::set<std::string>> documented_keys(const std::string& page) {
  std::map<std::string, std::set<std::string>> keys;
  std::string table;
  for (const std::string& line : lines_of(page)) {
    if (line.rfind("#", 0) == 0) {
      const auto open = line.find('['), close = line.find(']');
      table = open != std::string::npos && close != std::string::npos ? line.substr(open + 1, close - open - 1) : "";
    } else if (line.rfind("| `", 0) == 0) {
      keys[table].insert(line.substr(3, line.find('`', 3) - 3));
    }
  }
  return keys;
}

// Every key of a case file as (table, key); a boundary's name reads as NAME.
void collect(const toml::table& t, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto&& [k, node] : t) {
    const std::string key(k.str());
    if (const toml::table* sub = node.as_table()) {
      collect(*sub, path.empty() ? key : path == "boundary" ? "boundary.NAME" : path + "." + key, out);
      continue;
    }
    out.emplace_back(path, key);
  }
}

}  // namespace

TEST(KeysMd, IsWhatTheDeclarationsGenerate) {
  const std::string file = read_text(kKeysMd), generated = valvefsi::cases::keys_markdown();
  const auto a = lines_of(file), b = lines_of(generated);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  EXPECT_TRUE(file == generated)
      << kKeysMd.string() << " differs from what the key declarations generate, first at line " << i + 1
      << ":\n  file:      " << (i < a.size() ? a[i] : "(end of file)")
      << "\n  generated: " << (i < b.size() ? b[i] : "(end of page)")
      << "\nChange the key's declaration in apps/case/*_keys.cpp, not the page, then regenerate the page:\n"
         "  cmake --build build --target valvefsi_keys && build/apps/case/valvefsi_keys > cases/KEYS.md";
}

// The JSON Schema an editor checks case files with (tests/schema/check_cases.py runs it on the
// shipped and the bad cases) is generated from the same declarations.
TEST(KeysSchema, IsWhatTheDeclarationsGenerate) {
  const std::string file = read_text(kSchema), generated = valvefsi::cases::keys_schema_json();
  const auto a = lines_of(file), b = lines_of(generated);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  EXPECT_TRUE(file == generated) << kSchema.string() << " differs from what the key declarations generate, first at line "
                                 << i + 1 << "; regenerate it:\n"
                                    "  cmake --build build --target valvefsi_keys && "
                                    "build/apps/case/valvefsi_keys --schema > cases/valvefsi-case.schema.json";
}

// Every key row of KEYS.md is a property of the schema: one key, two documents, no drift.
TEST(KeysSchema, HasEveryKeyOfKeysMd) {
  const std::string schema = valvefsi::cases::keys_schema_json();
  std::size_t keys = 0;
  for (const auto& [table, names] : documented_keys(valvefsi::cases::keys_markdown()))
    for (const std::string& k : names) {
      ++keys;
      EXPECT_NE(schema.find("\"" + k + "\": {\"type\""), std::string::npos) << "[" << table << "] " << k;
    }
  EXPECT_GE(keys, 100u);
}

TEST(KeysMd, EveryRowHasTypeUnitDefaultAllowedAndMeaning) {
  std::size_t rows = 0;
  for (const std::string& line : lines_of(valvefsi::cases::keys_markdown())) {
    if (line.rfind("| `", 0) != 0) continue;
    ++rows;
    const auto cells = cells_of(line);
    ASSERT_EQ(cells.size(), 6u) << line;
    for (const std::string& c : cells) EXPECT_FALSE(c.empty()) << line;
  }
  EXPECT_GE(rows, 100u);  // 118 rows for 19 tables when this was written
}

TEST(KeysMd, DocumentsEveryKeyOfTheShippedCases) {
  const auto documented = documented_keys(valvefsi::cases::keys_markdown());
  std::size_t seen = 0;
  for (const auto& e : fs::directory_iterator(kSource / "cases")) {
    if (e.path().extension() != ".toml") continue;
    std::vector<std::pair<std::string, std::string>> keys;
    collect(toml::parse_file(e.path().string()), "", keys);
    for (const auto& [table, key] : keys) {
      ++seen;
      const auto t = documented.find(table);
      EXPECT_TRUE(t != documented.end() && t->second.count(key))
          << e.path().filename() << ": " << table << "." << key << " has no row in the generated KEYS.md";
    }
  }
  EXPECT_GT(seen, 300u);
}
