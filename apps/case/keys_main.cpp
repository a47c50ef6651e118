// valvefsi_keys: prints cases/KEYS.md, or with --schema cases/valvefsi-case.schema.json, as the
// key declarations generate them.
//   build/apps/case/valvefsi_keys > cases/KEYS.md
//   build/apps/case/valvefsi_keys --schema > cases/valvefsi-case.schema.json
#include "apps/case/keys_doc.hpp"
#include "apps/case/keys_schema.hpp"

#include <iostream>
#include <string_view>

int main(int argc, char** argv) {
  const bool schema = argc == 2 && std::string_view(argv[1]) == "--schema";
  if (argc > 2 || (argc == 2 && !schema)) {
    std::cerr << "usage: valvefsi_keys [--schema]\n";
    return 2;
  }
  std::cout << (schema ? valvefsi::cases::keys_schema_json() : valvefsi::cases::keys_markdown());
  return std::cout ? 0 : 1;
}
