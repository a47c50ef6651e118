#include "physics/urdf_numbers.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace valvefsi::physics::detail {
namespace {

constexpr const char* kEntries[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};

// The number the text holds: NaN when it is no number at all; ±inf and nan as written.
// `ok` is false for text strtod does not consume entirely ("abc", "1 kg").
double parse(const std::string& text, bool& ok) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  ok = !text.empty() && end && *end == '\0';
  return v;
}

// "NAME = TEXT UNIT must be ..." when `text` is not an allowed value, else "": a finite
// number, > 0 (`positive`) or >= 0 (`non_negative`). The text is quoted as given.
std::string problem(const std::string& name, const std::string& text, const char* unit, bool positive,
                    bool non_negative) {
  bool ok = false;
  const double v = parse(text, ok);
  if (!ok) return name + " = '" + text + "' is not a number (" + unit + ")";
  const std::string given = name + " = " + text + " " + unit;
  if (!std::isfinite(v)) return given + " is not finite";
  if (positive && !(v > 0)) return given + " must be positive";
  if (non_negative && v < 0) return given + " must be >= 0";
  return "";
}

}  // namespace

std::map<std::string, LinkText> link_texts(const TiXmlElement& robot) {
  std::map<std::string, LinkText> out;
  for (const TiXmlElement* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name) continue;
    LinkText& t = out[name];
    if (const TiXmlElement* inertial = link->FirstChildElement("inertial")) {
      if (const TiXmlElement* m = inertial->FirstChildElement("mass"))
        if (const char* v = m->Attribute("value")) t.mass = v;
      if (const TiXmlElement* i = inertial->FirstChildElement("inertia"))
        for (const char* e : kEntries)
          if (const char* v = i->Attribute(e)) t.inertia[e] = v;
    }
    if (const TiXmlElement* c = link->FirstChildElement("collision"))
      if (const TiXmlElement* g = c->FirstChildElement("geometry"))
        if (const TiXmlElement* b = g->FirstChildElement("box"))
          if (const char* v = b->Attribute("size")) t.box_size = v;
  }
  return out;
}

void check_inertial_text(const LinkText& text, bool rotates, const std::string& where) {
  if (const std::string why = problem("mass", text.mass, "kg/m", true, true); !why.empty())
    throw std::runtime_error(where + ": " + why);
  for (const char* e : kEntries) {
    const auto it = text.inertia.find(e);
    if (it == text.inertia.end()) continue;  // urdfdom itself requires what it needs
    const std::string name = e;
    const bool diagonal = name == "ixx" || name == "iyy" || name == "izz";
    // izz is the moment a planar body turns with: > 0 on a revolute joint; the other moments of
    // inertia, unused in 2D, still cannot be negative; products of inertia can, but not be NaN.
    const std::string why = problem("inertia " + name, it->second, "kg m^2/m", rotates && name == "izz", diagonal);
    if (!why.empty()) throw std::runtime_error(where + ": " + why);
  }
}

std::string box_size_problem(const LinkText& text) {
  if (text.box_size.empty()) return "";
  std::istringstream in(text.box_size);
  std::string word;
  int finite = 0, words = 0;
  while (in >> word) {
    bool ok = false;
    const double v = parse(word, ok);
    ++words;
    finite += ok && std::isfinite(v);
  }
  if (words == 3 && finite == 3) return "";
  return "collision box size = '" + text.box_size + "' is not three finite numbers (thickness, length, depth [m])";
}

}  // namespace valvefsi::physics::detail
