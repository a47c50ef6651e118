#include "tests/fuzz/fuzz_support.hpp"

#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <typeinfo>
#include <vector>

namespace valvefsi::fuzz {
namespace {

std::filesystem::path make_scratch() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/valvefsi-fuzz-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) {
    std::perror("valvefsi fuzz: mkdtemp");
    std::abort();
  }
  return buf.data();
}

struct Scratch {
  std::filesystem::path dir = make_scratch();
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

std::string demangle(const char* name) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(name, nullptr, nullptr, &status), std::free);
  return status == 0 && d ? d.get() : name;
}

}  // namespace

const std::filesystem::path& scratch() {
  static const Scratch s;
  return s.dir;
}

std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const auto p = scratch() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "valvefsi fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p;
}

void unexpected(const char* harness, const std::exception* e) {
  if (e)
    std::fprintf(stderr, "%s: unexpected exception %s: %s\n", harness, demangle(typeid(*e).name()).c_str(), e->what());
  else
    std::fprintf(stderr, "%s: unexpected exception of a type not derived from std::exception\n", harness);
  std::abort();
}

void fail(const char* harness, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", harness, what.c_str());
  std::abort();
}

}  // namespace valvefsi::fuzz
