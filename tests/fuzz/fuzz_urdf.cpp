// Harness 2: a URDF file (physics::read_joint, physics::read_joints). Asserts that any input gives
// a joint or a std::runtime_error (rigid_joint.hpp lists them) and nothing else.
//
// Input: the URDF file's bytes. The joint asked for is the name of the file's first <joint>
// (found by a plain text scan, so a broken file still names one), else "hinge"; then every
// joint of the file is read too.

#include "physics/rigid_joint.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

using namespace valvefsi;

namespace {
std::string first_joint_name(std::string_view xml) {
  const auto joint = xml.find("<joint");
  if (joint == std::string_view::npos) return "hinge";
  const auto attr = xml.find("name=\"", joint);
  if (attr == std::string_view::npos) return "hinge";
  const auto b = attr + 6, e = xml.find('"', b);
  return std::string(xml.substr(b, e == std::string_view::npos ? e : e - b));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml = fuzz::as_text(data, size);
  const auto file = fuzz::write_file("joint.urdf", xml);
  const std::string name = first_joint_name(xml);
  fuzz::expect_only<std::runtime_error>("fuzz_urdf", [&] { (void)physics::read_joint(file, name); });
  fuzz::expect_only<std::runtime_error>("fuzz_urdf", [&] { (void)physics::read_joints(file); });
  return 0;
}
