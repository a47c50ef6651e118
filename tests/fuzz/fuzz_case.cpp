// Harness 1: a case file with --set overrides (cases::read_case). Asserts that any input gives a
// CaseConfig or a cases::CaseError and nothing else, and that an accepted case can be written
// back as the resolved case.toml a run writes (cases::to_toml, cases::case_settings).
//
// Input: the case file's bytes, then optionally a NUL byte and the overrides, separated by NUL
// bytes: "TOML\0time.dt=0.1\0mesh.order=1". A NUL separates them as the command line does (an
// argument cannot hold one). The file is written as case.toml into a folder that also holds
// urdf/ (copies of cases/urdf/*.urdf, which the shipped cases name as "urdf/X.urdf") and
// mesh.msh (a file for mesh.source = "file", which the case reader checks only for existence).

#include "apps/case/case_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace valvefsi;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path dir = fuzz::scratch();
  fs::create_directories(dir / "urdf");
  for (const auto& e : fs::directory_iterator(fs::path(VALVEFSI_SOURCE_DIR) / "cases" / "urdf"))
    if (e.path().extension() == ".urdf") fs::copy_file(e.path(), dir / "urdf" / e.path().filename());
  fuzz::write_file("mesh.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in = fuzz::as_text(data, size);
  std::size_t end = in.find('\0');
  const fs::path file = fuzz::write_file("case.toml", in.substr(0, end));
  std::vector<std::string> sets;
  while (end != std::string_view::npos) {
    const std::size_t next = in.find('\0', end + 1);
    sets.emplace_back(in.substr(end + 1, next == std::string_view::npos ? next : next - end - 1));
    end = next;
  }
  fuzz::expect_only<cases::CaseError>("fuzz_case", [&] {
    const cases::CaseConfig c = cases::read_case(file, sets);
    // A run writes the resolved case next: that must not fail on what the reader accepted.
    try {
      (void)cases::to_toml(c);
      (void)cases::case_settings(c);
    } catch (const std::exception& e) {
      fuzz::unexpected("fuzz_case (to_toml of an accepted case)", &e);
    }
  });
  return 0;
}
