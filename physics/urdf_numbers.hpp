#pragma once
// Internal to physics/rigid_joint.cpp: the numbers of a URDF link's <inertial> and collision
// box as the file writes them. urdfdom reads "nan", "inf" or "abc" as 0 (one bad entry zeroes
// the whole inertia) and drops a box it cannot read, so its values would give messages about
// numbers the file does not hold ("mass = 0 kg/m must be positive" for mass="nan", "has no
// <collision> box" for size="0.001 inf 1"); these are checked from the text.

#include <map>
#include <string>

class TiXmlElement;

namespace valvefsi::physics::detail {

// A link's <mass value>, <inertia ixx ... izz> and <collision> <box size>, as written; an
// absent attribute is "" (an absent inertia entry is not in the map).
struct LinkText {
  std::string mass;
  std::map<std::string, std::string> inertia;  // "ixx", "ixy", "ixz", "iyy", "iyz", "izz"
  std::string box_size;
};

// Link name -> its text, for every named <link> of `robot`.
std::map<std::string, LinkText> link_texts(const TiXmlElement& robot);

// Throws std::runtime_error "WHERE: mass = TEXT kg/m ..." for a mass that is not a positive
// finite number, or an inertia entry that is not finite, a negative ixx/iyy/izz, or an izz
// that is not positive (the moment a 2D body turns with; `rotates`: revolute joints only).
void check_inertial_text(const LinkText& text, bool rotates, const std::string& where);

// The reason a box size text urdfdom dropped is unusable: "collision box size = '0.001 inf 1'
// is not three finite numbers"; "" when the link has no box text.
std::string box_size_problem(const LinkText& text);

}  // namespace valvefsi::physics::detail
