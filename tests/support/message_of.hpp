#pragma once
// The message of the std::runtime_error a call throws, or "(no exception)": for tests that
// check what an error says.

#include <functional>
#include <stdexcept>
#include <string>

namespace valvefsi::testsupport {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace valvefsi::testsupport
