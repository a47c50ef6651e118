#include "physics/rigid_joint.hpp"

#include "physics/urdf_numbers.hpp"

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace valvefsi::physics {
namespace {

constexpr double kTol = 1e-9;
constexpr double kDensestSolid = 22590;  // kg/m^3, osmium

// The byte offset of the first sequence that is not UTF-8, or npos. Debian's TinyXML 2.6.2 skips
// a multi-byte character by its lead byte's length, past the end of the text when the file
// ends inside one (a heap overread found by fuzz_urdf, issue 18); XML is UTF-8 unless it says
// otherwise, and a URDF file has no reason to.
std::size_t first_non_utf8(const std::string& s) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  for (std::size_t i = 0, n = s.size(); i < n;) {
    const unsigned c = b[i];
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (len == 0 || i + len > n) return i;
    for (int k = 1; k < len; ++k)
      if ((b[i + k] & 0xc0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

// Collects urdfdom's console_bridge messages instead of printing them.
class Capture final : public console_bridge::OutputHandler {
 public:
  std::string last_error;  // all error messages, joined by "; "
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error += (last_error.empty() ? "" : "; ") + text;
  }
};

struct Parsed {
  urdf::ModelInterfaceSharedPtr model;
  std::map<std::string, std::string> initial_attr;  // joint name → valvefsi_initial text
  std::map<std::string, detail::LinkText> links;  // link name → its inertial and box numbers as written
};

// urdfdom lets a second joint to the same child link replace the first in its tree: the body
// would hang on whichever joint it kept. A link has one parent joint.
void check_one_parent_per_link(const std::string& f, const urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint;  // child link → the first joint naming it
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, first] = parent_joint.emplace(joint->child_link_name, name);
    if (!first)
      throw std::runtime_error(f + ": link '" + joint->child_link_name + "' is the child of two joints, '" +
                               it->second + "' and '" + name + "' (a link has one parent joint)");
  }
}

Parsed parse(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw std::runtime_error(f + ": cannot open the URDF file (missing or unreadable)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  if (const std::size_t at = first_non_utf8(xml); at != std::string::npos)
    throw std::runtime_error(f + ": byte " + std::to_string(at + 1) + " is not UTF-8 text (a URDF file is XML in UTF-8)");

  Parsed p;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw std::runtime_error(f + ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol()) +
                             ": XML syntax error: " + one_line(doc.ErrorDesc()));
  if (const TiXmlElement* robot = doc.FirstChildElement("robot")) {
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
      if (const char* name = j->Attribute("name"))
        if (const char* v = j->Attribute("valvefsi_initial")) p.initial_attr[name] = v;
    p.links = detail::link_texts(*robot);
  }

  static std::mutex mutex;
  std::lock_guard lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  try {
    p.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.last_error = e.what();
    p.model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!p.model)
    throw std::runtime_error(f + ": invalid URDF: " +
                             one_line(capture.last_error.empty() ? "urdfdom gave no reason" : capture.last_error));
  check_one_parent_per_link(f, *p.model);
  return p;
}

// The in-plane angle ψ of a pose's rotation; throws if it turns out of the x-y plane.
double in_plane_angle(const urdf::Rotation& r, const std::string& where) {
  double roll, pitch, yaw;
  r.getRPY(roll, pitch, yaw);
  if (std::abs(roll) > kTol || std::abs(pitch) > kTol)
    throw std::runtime_error(where + " is rotated out of the x-y plane (roll " + num(roll) + ", pitch " +
                             num(pitch) + "; only rpy = 0 0 ψ is allowed in 2D)");
  return yaw;
}

const char* type_name(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// A body the file's numbers could be: its inertia tensor positive semi-definite (the 2D files
// leave ixx, iyy at 0), no denser than osmium in its collision box, izz (revolute) no more than
// its mass at the box's farthest points, and stops less than a turn apart. Without these a URDF with
// mass = 1e300 passed check and its run hung or failed on a non-finite residual, and an
// indefinite tensor passed (scripts/mutation_campaign.py).
void check_realisable(const urdf::Inertial& in, const RigidJoint& r, bool revolute, const std::string& ln,
                      const std::string& jn) {
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (smallest < -1e-12 * inertia.cwiseAbs().maxCoeff())
    throw std::runtime_error(ln + ": the inertia tensor (ixx ... izz) is not positive semi-definite (eigenvalue " +
                             num(smallest) + " kg m^2/m): no body has it");
  const double length = r.box.x(), thickness = r.box.y();
  const double heaviest = kDensestSolid * length * thickness;
  if (!r.shape.empty()) {  // a shape file's size is the mesher's to read: only the turn is checked here
  } else if (in.mass > heaviest)
    throw std::runtime_error(ln + ": mass = " + num(in.mass) + " kg/m is more than its collision box (" + num(length) +
                             " m x " + num(thickness) + " m) holds of the densest solid (osmium, 22590 kg/m^3): " +
                             num(heaviest) + " kg/m");
  const double izz_max = in.mass * (length * length + thickness * thickness);
  if (r.shape.empty() && revolute && in.izz > izz_max)
    throw std::runtime_error(ln + ": inertia izz = " + num(in.izz) + " kg m^2/m is more than its mass can have about "
                             "its centre inside its collision box, m (l^2 + t^2) = " + num(izz_max));
  if (revolute && r.upper - r.lower > 2 * M_PI)
    throw std::runtime_error(jn + ": limits [" + num(r.lower) + ", " + num(r.upper) +
                             "] rad span more than a turn (2 pi): a joint that turns round has no stops");
}

struct JointFrame {
  double psi = 0, sign = 1;  // the origin's in-plane rotation; +1 for an axis along +z, −1 along −z
};

// Origin and axis: the joint's frame in the root's x-y plane.
JointFrame read_frame(const urdf::Joint& j, const std::string& jn, bool revolute, RigidJoint& r) {
  const auto& o = j.parent_to_joint_origin_transform;
  JointFrame fr;
  fr.psi = in_plane_angle(o.rotation, jn + ": origin");
  if (std::abs(o.position.z) > kTol)
    throw std::runtime_error(jn + ": origin z = " + num(o.position.z) + " is not in the x-y plane");
  r.origin = {o.position.x, o.position.y};
  const Eigen::Vector3d a(j.axis.x, j.axis.y, j.axis.z);
  std::ostringstream axis_os;
  axis_os.precision(12);
  axis_os << '(' << a.x() << ' ' << a.y() << ' ' << a.z() << ')';
  const std::string axis_text = axis_os.str();
  if (a.norm() == 0) throw std::runtime_error(jn + ": axis " + axis_text + " is zero");
  const Eigen::Vector3d u = a.normalized();
  if (revolute) {
    if (std::abs(u.x()) > kTol || std::abs(u.y()) > kTol)
      throw std::runtime_error(jn + ": revolute axis " + axis_text + " is not along ±z (2D: rotation in the x-y plane)");
    fr.sign = u.z() > 0 ? 1 : -1;
  } else {
    if (std::abs(u.z()) > kTol)
      throw std::runtime_error(jn + ": prismatic axis " + axis_text + " has a z component (2D: it must lie in the x-y plane)");
    const Eigen::Vector2d v(u.x(), u.y());
    r.axis = Eigen::Vector2d(std::cos(fr.psi) * v.x() - std::sin(fr.psi) * v.y(),
                             std::sin(fr.psi) * v.x() + std::cos(fr.psi) * v.y()).normalized();
  }
  return fr;
}

// Limits and the initial position (urdfdom itself rejects a revolute/prismatic joint without <limit>).
void read_limits(const Parsed& p, const urdf::Joint& j, const std::string& jn, bool revolute, const JointFrame& fr,
                 RigidJoint& r) {
  if (!j.limits) throw std::runtime_error(jn + ": no <limit> (lower/upper give the stops)");
  const double lo = j.limits->lower, hi = j.limits->upper;
  if (!(lo <= hi))
    throw std::runtime_error(jn + ": limit lower = " + num(lo) + " is greater than upper = " + num(hi));
  double q0 = 0;
  if (const auto it = p.initial_attr.find(j.name); it != p.initial_attr.end()) {
    std::istringstream in(it->second);
    in >> q0;
    if (!in || !(in >> std::ws).eof() || !std::isfinite(q0))
      throw std::runtime_error(jn + ": valvefsi_initial = '" + it->second + "' is not a number");
  }
  if (q0 < lo || q0 > hi)
    throw std::runtime_error(jn + ": initial position valvefsi_initial = " + num(q0) + " is outside the limits [" +
                             num(lo) + ", " + num(hi) + "]");
  if (revolute) {
    // θ = ψ + sign q.
    r.lower = fr.sign > 0 ? fr.psi + lo : fr.psi - hi;
    r.upper = fr.sign > 0 ? fr.psi + hi : fr.psi - lo;
    r.initial = fr.psi + fr.sign * q0;
  } else {
    r.lower = lo, r.upper = hi, r.initial = q0;
  }
}

// A collision shape from a file: <mesh filename="leaflet.brep"/>, relative to the URDF's folder
// (or absolute), placed in the link frame by the collision origin (in the plane).
void read_shape(const std::filesystem::path& urdf, const urdf::Mesh& mesh, const urdf::Pose& origin,
                const std::string& ln, RigidJoint& r) {
  if (mesh.filename.rfind("package://", 0) == 0 || mesh.filename.find("://") != std::string::npos)
    throw std::runtime_error(ln + ": collision mesh '" + mesh.filename + "' must be a file path (relative to the URDF's "
                             "folder, or absolute), not a URL");
  const std::filesystem::path file = std::filesystem::path(mesh.filename).is_absolute()
                                         ? std::filesystem::path(mesh.filename)
                                         : urdf.parent_path() / mesh.filename;
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error(ln + ": collision mesh '" + mesh.filename + "' not found (" + file.string() + ")");
  const std::string ext = file.extension().string();
  if (ext != ".brep" && ext != ".step" && ext != ".stp")
    throw std::runtime_error(ln + ": collision mesh '" + mesh.filename + "' is not a .brep or .step shape");
  if (std::abs(mesh.scale.x - 1) > kTol || std::abs(mesh.scale.y - 1) > kTol || std::abs(mesh.scale.z - 1) > kTol)
    throw std::runtime_error(ln + ": collision mesh scale must be 1 1 1 (the shape file is in metres)");
  const double yaw = in_plane_angle(origin.rotation, ln + ": collision origin");
  if (std::abs(origin.position.z) > kTol) throw std::runtime_error(ln + ": collision origin must lie in the plane z = 0");
  r.shape = std::filesystem::absolute(file).lexically_normal();
  r.shape_offset = {origin.position.x, origin.position.y};
  r.shape_yaw = yaw;
}

// The collision box along the link's −y: length, thickness and offset; or a shape file.
void read_collision(const std::filesystem::path& urdf, const urdf::Link& child, const detail::LinkText* text,
              const std::string& ln, RigidJoint& r) {
  const urdf::Box* box = nullptr;
  if (child.collision && child.collision->geometry) box = dynamic_cast<const urdf::Box*>(child.collision->geometry.get());
  const auto* mesh = child.collision && child.collision->geometry
                         ? dynamic_cast<const urdf::Mesh*>(child.collision->geometry.get())
                         : nullptr;
  if (mesh && child.collision_array.size() <= 1) return read_shape(urdf, *mesh, child.collision->origin, ln, r);
  if (!box) {
    if (const std::string why = text ? detail::box_size_problem(*text) : ""; !why.empty())
      throw std::runtime_error(ln + ": " + why);
    const bool other = child.collision && child.collision->geometry;
    throw std::runtime_error(ln + (other ? ": collision geometry is not a <box> or a <mesh> shape file"
                                         : " has no <collision> shape (a <box>, or a <mesh filename=...> .brep/.step)") +
                             " (the box gives length and thickness)");
  }
  if (child.collision_array.size() > 1)
    throw std::runtime_error(ln + " has " + std::to_string(child.collision_array.size()) +
                             " <collision> elements; exactly one box is expected");
  const auto& co = child.collision->origin;
  const double box_psi = in_plane_angle(co.rotation, ln + ": collision origin");
  if (std::abs(box_psi) > kTol || std::abs(co.position.x) > kTol || std::abs(co.position.z) > kTol)
    throw std::runtime_error(ln + ": collision box must be centred on the link's y axis with no rotation (origin xyz 0 −offset 0, rpy 0 0 0)");
  if (!(box->dim.x > 0) || !(box->dim.y > 0))
    throw std::runtime_error(ln + ": collision box size " + num(box->dim.x) + " " + num(box->dim.y) +
                             " must be positive (thickness along x, length along y)");
  r.box = {box->dim.y, box->dim.x};
  r.box_offset = -co.position.y;
}

RigidJoint convert(const std::string& f, const Parsed& p, const urdf::Joint& j) {
  const std::string jn = f + ": joint '" + j.name + "'";
  RigidJoint r;
  r.name = j.name, r.parent = j.parent_link_name, r.child = j.child_link_name;
  if (j.type == urdf::Joint::REVOLUTE) r.type = RigidJoint::Type::Revolute;
  else if (j.type == urdf::Joint::PRISMATIC) r.type = RigidJoint::Type::Prismatic;
  else
    throw std::runtime_error(jn + " is of type " + type_name(j.type) +
                             "; only revolute and prismatic joints are supported");
  const bool revolute = r.type == RigidJoint::Type::Revolute;

  const auto root = p.model->getRoot();
  if (!root || r.parent != root->name)
    throw std::runtime_error(jn + ": parent link '" + r.parent + "' is not the root link '" +
                             (root ? root->name : std::string("?")) + "' (joint origins are read in the root frame)");
  const auto child = p.model->getLink(r.child);
  if (!child) throw std::runtime_error(jn + ": child link '" + r.child + "' not found");
  const std::string ln = f + ": link '" + r.child + "' (child of joint '" + j.name + "')";

  read_limits(p, j, jn, revolute, read_frame(j, jn, revolute, r), r);

  // Inertial, per metre of depth, moved to the hinge.
  if (!child->inertial) throw std::runtime_error(ln + " has no <inertial> (mass and inertia per metre of depth)");
  const auto& in = *child->inertial;
  in_plane_angle(in.origin.rotation, ln + ": inertial origin");
  const auto text = p.links.find(r.child);
  if (text != p.links.end()) detail::check_inertial_text(text->second, revolute, ln);
  if (!(in.mass > 0)) throw std::runtime_error(ln + ": mass = " + num(in.mass) + " kg/m must be positive");
  if (revolute ? !(in.izz > 0) : !(in.izz >= 0))
    throw std::runtime_error(ln + ": inertia izz = " + num(in.izz) + " kg m^2/m must be positive");
  const double cx = in.origin.position.x, cy = in.origin.position.y;
  r.mass = in.mass;
  r.inertia = in.izz + in.mass * (cx * cx + cy * cy);

  read_collision(f, *child, text != p.links.end() ? &text->second : nullptr, ln, r);
  check_realisable(in, r, revolute, ln, jn);
  return r;
}

void check_dim(int dim) {
  if (dim != 2) throw std::invalid_argument("read_joints: only dim = 2 is supported, got " + std::to_string(dim));
}

}  // namespace

std::vector<RigidJoint> read_joints(const std::filesystem::path& urdf, int dim) {
  check_dim(dim);
  const Parsed p = parse(urdf);
  std::vector<RigidJoint> out;
  for (const auto& [name, joint] : p.model->joints_) out.push_back(convert(urdf.string(), p, *joint));
  return out;
}

RigidJoint read_joint(const std::filesystem::path& urdf, const std::string& joint_name, int dim) {
  check_dim(dim);
  const Parsed p = parse(urdf);
  const auto joint = p.model->getJoint(joint_name);
  if (!joint) {
    std::string names;
    for (const auto& [name, j] : p.model->joints_) names += (names.empty() ? "" : ", ") + name;
    throw std::runtime_error(urdf.string() + ": no joint named '" + joint_name + "' (joints: " +
                             (names.empty() ? "none" : names) + ")");
  }
  return convert(urdf.string(), p, *joint);
}

}  // namespace valvefsi::physics
