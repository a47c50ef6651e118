// valvefsi_keys: prints cases/KEYS.md as the key declarations generate it.
//   build/apps/case/valvefsi_keys > cases/KEYS.md
#include "apps/case/keys_doc.hpp"

#include <iostream>

int main() {
  std::cout << valvefsi::cases::keys_markdown();
  return std::cout ? 0 : 1;
}
