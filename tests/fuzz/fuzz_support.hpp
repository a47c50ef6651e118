#pragma once
// What the four harnesses share: a scratch folder for the readers that take a path, and the
// one rule every harness asserts: a reader given any bytes returns, or throws the exception
// type it documents. Anything else thrown is reported (type and message) and aborts, so that
// libFuzzer saves the input as a crash; sanitizer reports, timeouts and memory blow-ups are
// libFuzzer's own findings (scripts/fuzz.sh sets -timeout and -rss_limit_mb).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

namespace valvefsi::fuzz {

// This process's scratch folder (mkdtemp under $TMPDIR), removed at a normal exit.
const std::filesystem::path& scratch();

// Writes `bytes` to scratch()/name and returns the path.
std::filesystem::path write_file(const std::string& name, std::string_view bytes);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Prints "HARNESS: unexpected exception TYPE: WHAT" on stderr and aborts (e = nullptr: a type
// not derived from std::exception).
[[noreturn]] void unexpected(const char* harness, const std::exception* e);

// A broken property of a reader's result: prints "HARNESS: WHAT" and aborts.
[[noreturn]] void fail(const char* harness, const std::string& what);

// Runs f(); Expected (or a type derived from it) is the reader's answer to bad input and is
// swallowed, anything else thrown is a finding.
template <class Expected, class F>
void expect_only(const char* harness, F&& f) {
  try {
    f();
  } catch (const Expected&) {
  } catch (const std::exception& e) {
    unexpected(harness, &e);
  } catch (...) {
    unexpected(harness, nullptr);
  }
}

}  // namespace valvefsi::fuzz
