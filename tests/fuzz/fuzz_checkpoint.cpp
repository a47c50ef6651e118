// Harness 4: a checkpoint file (solver::CheckpointReader) and reading its sections. Asserts that
// opening any file, and reading any of its sections the way the program's parts read them,
// gives values or a solver::CheckpointError and nothing else.
//
// Input: the file's bytes ("VFSICK04", sections with names, versions, lengths and checksums:
// solver/checkpoint.hpp). Read twice: as they are, and with every section's checksum made right
// where the layout can be followed, since a mutated payload almost never matches its checksum
// and would otherwise never reach the sections' readers. The seeds are real checkpoints.
//
// Each section is read with the calls of its loader, in the same order (the parts themselves
// need a whole run to be built): tests/fuzz/checkpoint_sections.hpp, which a ctest holds to the
// checkpoints the program writes. The mesh section is read by the program's own
// solver::load_mesh_section.

#include "solver/checkpoint.hpp"
#include "solver/mesh_section.hpp"
#include "tests/fuzz/checkpoint_sections.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

using namespace valvefsi;
using solver::CheckpointError;
using solver::CheckpointReader;
using solver::SectionReader;

namespace {

// The checkpoint's checksum of a section's payload (solver/checkpoint.cpp: FNV-1a, 64 bits).
std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// `b` with the checksum after each section's payload recomputed, as far as the layout (magic,
// count, then per section: name length, name, version, payload length, payload, checksum) fits.
std::string with_checksums(std::string b) {
  auto int64_at = [&](std::size_t p, std::int64_t& v) {
    if (p + 8 > b.size()) return false;
    std::memcpy(&v, b.data() + p, 8);
    return true;
  };
  std::int64_t count = 0;
  if (b.compare(0, 8, "VFSICK04") != 0 || !int64_at(8, count)) return b;
  std::size_t p = 16;
  for (std::int64_t k = 0; k < count; ++k) {
    std::int64_t name_length = 0, payload = 0;
    if (!int64_at(p, name_length) || name_length < 0 || name_length > 256) break;
    p += 8 + std::size_t(name_length) + 8;  // name, version
    if (!int64_at(p, payload) || payload < 0 || std::uint64_t(payload) + 8 > b.size() - p - 8) break;
    p += 8;
    const std::uint64_t sum = fnv1a(std::string_view(b).substr(p, std::size_t(payload)));
    p += std::size_t(payload);
    std::memcpy(b.data() + p, &sum, 8);
    p += 8;
  }
  return b;
}

void read_checkpoint(const std::string& bytes) {
  const auto file = fuzz::write_file("checkpoint.bin", bytes);
  std::unique_ptr<CheckpointReader> r;
  fuzz::expect_only<CheckpointError>("fuzz_checkpoint", [&] { r = std::make_unique<CheckpointReader>(file); });
  if (!r) return;
  for (const fuzz::CheckpointSection& sec : fuzz::checkpoint_sections()) {
    bool found = false;
    fuzz::expect_only<CheckpointError>("fuzz_checkpoint", [&] {
      SectionReader s = r->section(sec.name, sec.version);
      found = true;
      sec.read(s);
    });
    if (found)  // then it is of that version, and asking for another one is refused
      fuzz::expect_only<CheckpointError>("fuzz_checkpoint", [&] {
        (void)r->section(sec.name, sec.version + 1);
        fuzz::fail("fuzz_checkpoint", std::string("section '") + sec.name + "' was read under another version");
      });
  }
  fuzz::expect_only<CheckpointError>("fuzz_checkpoint", [&] {
    const mesh::Mesh m = solver::load_mesh_section(*r);
    // The problems index the nodes with these without checking again.
    const int n = m.num_nodes();
    for (const auto& c : m.cells)
      for (int k : c)
        if (k < 0 || k >= n) fuzz::fail("fuzz_checkpoint", "a cell's node index is out of range");
    for (const auto& f : m.facets)
      for (int k : f)
        if (k < 0 || k >= n) fuzz::fail("fuzz_checkpoint", "a facet's node index is out of range");
    if (m.facet_group.size() != m.facets.size())
      fuzz::fail("fuzz_checkpoint", "facets and facet groups differ in number");
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(fuzz::as_text(data, size));
  read_checkpoint(bytes);
  const std::string fixed = with_checksums(bytes);
  if (fixed != bytes) read_checkpoint(fixed);
  return 0;
}
