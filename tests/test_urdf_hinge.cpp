// Rigid joints from URDF: the TU/e leaflet file gives exactly its documented numbers, the
// conventions (axis −z, turned origins, prismatic axes) convert as the header says, and
// every broken file in tests/urdf/ is rejected with one line naming file, joint/link and reason.

#include "physics/rigid_joint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

using valvefsi::physics::read_joint;
using valvefsi::physics::read_joints;
using valvefsi::physics::RigidJoint;

namespace {

const std::filesystem::path kSource = VALVEFSI_SOURCE_DIR;
const std::filesystem::path kTue = kSource / "cases/urdf/tue_leaflet.urdf";
std::filesystem::path broken(const std::string& name) { return kSource / "tests/urdf" / (name + ".urdf"); }

}  // namespace

TEST(UrdfHinge, TueLeafletHasTheDocumentedNumbers) {
  const RigidJoint j = read_joint(kTue, "hinge");
  EXPECT_EQ(j.type, RigidJoint::Type::Revolute);
  EXPECT_EQ(j.name, "hinge");
  EXPECT_EQ(j.parent, "channel");
  EXPECT_EQ(j.child, "leaflet");
  EXPECT_DOUBLE_EQ(j.origin.x(), 0.04);
  EXPECT_DOUBLE_EQ(j.origin.y(), 0.02);
  EXPECT_EQ(j.axis, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(j.lower, 0.384);
  EXPECT_DOUBLE_EQ(j.upper, 1.62);
  EXPECT_DOUBLE_EQ(j.initial, 0.384);
  EXPECT_DOUBLE_EQ(j.box.x(), 0.022);  // length
  EXPECT_DOUBLE_EQ(j.box.y(), 0.001);  // thickness
  EXPECT_DOUBLE_EQ(j.box_offset, 0.011);
  // m = ρ l t = 1100 · 0.022 · 0.001 per metre of depth.
  EXPECT_NEAR(j.mass, 1100 * 0.022 * 0.001, 1e-15);
  // The thesis's I = 3.9e-6 about the hinge: izz about the centre of mass + m (l/2)².
  EXPECT_NEAR(j.inertia, 3.9e-6, 1e-18);
  // ... within 0.2 % of the uniform plate's m l²/3 = 3.904e-6.
  const double plate = j.mass * j.box.x() * j.box.x() / 3;
  EXPECT_NEAR(plate, 3.904e-6, 1e-9);
  EXPECT_LT(std::abs(j.inertia - plate) / plate, 2e-3);
  // The closed leaflet's tip: x_h + l (sin θ, −cos θ) is downstream of and below the hinge.
  const Eigen::Vector2d tip = j.origin + j.box.x() * Eigen::Vector2d(std::sin(j.initial), -std::cos(j.initial));
  EXPECT_GT(tip.x(), j.origin.x());
  EXPECT_LT(tip.y(), j.origin.y());

  const auto all = read_joints(kTue);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].name, "hinge");
  EXPECT_DOUBLE_EQ(all[0].inertia, j.inertia);
}

// A shape file instead of a box: resolved against the URDF's folder; the joint and the mass
// properties as with the box.
TEST(UrdfHinge, ACollisionMeshGivesTheShapeFile) {
  const RigidJoint box = read_joint(kTue, "hinge");
  const RigidJoint j = read_joint(kSource / "cases/urdf/tue_leaflet_geometry.urdf", "hinge");
  EXPECT_EQ(j.shape, (kSource / "cases/geometry/tue_leaflet.brep").lexically_normal());
  EXPECT_EQ(j.shape_offset, Eigen::Vector2d::Zero());
  EXPECT_EQ(j.shape_yaw, 0.0);
  EXPECT_EQ(j.box, Eigen::Vector2d::Zero());
  EXPECT_EQ(j.origin, box.origin);
  EXPECT_EQ(j.inertia, box.inertia);
  EXPECT_EQ(j.lower, box.lower);
  EXPECT_EQ(j.upper, box.upper);
  EXPECT_TRUE(box.shape.empty());
}

TEST(UrdfHinge, MinusZAxisAndTurnedOriginGiveRightHandedAngles) {
  // θ = ψ − q with ψ = 0.1: q ∈ [−0.5, 0.2] → θ ∈ [−0.1, 0.6], q0 = −0.3 → θ0 = 0.4.
  const RigidJoint j = read_joint(broken("hinge_minus_z"), "pivot");
  EXPECT_NEAR(j.lower, -0.1, 1e-15);
  EXPECT_NEAR(j.upper, 0.6, 1e-15);
  EXPECT_NEAR(j.initial, 0.4, 1e-15);
  // Parallel axis with an off-line centre of mass (0.001, −0.01).
  EXPECT_NEAR(j.inertia, 1e-6 + 0.02 * (0.001 * 0.001 + 0.01 * 0.01), 1e-18);
  EXPECT_DOUBLE_EQ(j.box.x(), 0.02);
  EXPECT_DOUBLE_EQ(j.box.y(), 0.001);
}

TEST(UrdfHinge, PrismaticBlockSlidesAlongItsTurnedAxis) {
  const RigidJoint j = read_joint(broken("block"), "slide");
  EXPECT_EQ(j.type, RigidJoint::Type::Prismatic);
  EXPECT_NEAR(j.axis.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(j.axis.y(), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(j.origin.x(), 0.05);
  EXPECT_DOUBLE_EQ(j.origin.y(), 0.01);
  EXPECT_DOUBLE_EQ(j.lower, -0.002);
  EXPECT_DOUBLE_EQ(j.upper, 0.003);
  EXPECT_DOUBLE_EQ(j.initial, 0.001);
  EXPECT_DOUBLE_EQ(j.mass, 0.5);
  EXPECT_DOUBLE_EQ(j.inertia, 0);  // allowed: a sliding body does not rotate
  EXPECT_DOUBLE_EQ(j.box.x(), 0.004);
  EXPECT_DOUBLE_EQ(j.box.y(), 0.01);
  EXPECT_DOUBLE_EQ(j.box_offset, 0);
}

TEST(UrdfHinge, OnlyTwoDimensions) {
  EXPECT_THROW(read_joints(kTue, 3), std::invalid_argument);
}

namespace {

struct BadCase {
  std::filesystem::path file;
  std::string joint;                 // "" → read_joints
  std::vector<std::string> expect;   // substrings of the message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file.filename(); }

class UrdfErrors : public ::testing::TestWithParam<BadCase> {};

}  // namespace

TEST_P(UrdfErrors, OneLineWithFileNameAndReason) {
  const BadCase& c = GetParam();
  std::string message;
  try {
    if (c.joint.empty()) read_joints(c.file);
    else read_joint(c.file, c.joint);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "no error for " << c.file;
  EXPECT_EQ(message.rfind(c.file.string(), 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const auto& s : c.expect) EXPECT_NE(message.find(s), std::string::npos) << "'" << s << "' not in: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    BrokenFiles, UrdfErrors,
    ::testing::Values(
        BadCase{broken("does_not_exist"), "hinge", {"cannot open the URDF file"}},
        BadCase{broken("syntax_error"), "hinge", {"XML syntax error", ":15:3:", "Error reading end tag"}},
        BadCase{kTue, "flap", {"no joint named 'flap'", "(joints: hinge)"}},
        BadCase{broken("fixed_joint"), "hinge", {"joint 'hinge'", "of type fixed", "only revolute and prismatic"}},
        BadCase{broken("continuous_joint"), "", {"joint 'hinge'", "of type continuous"}},
        BadCase{broken("floating_joint"), "hinge", {"joint 'hinge'", "of type floating"}},
        BadCase{broken("planar_joint"), "hinge", {"joint 'hinge'", "of type planar"}},
        BadCase{broken("missing_limit"), "hinge", {"invalid URDF", "Joint [hinge]", "does not specify limits"}},
        BadCase{broken("lower_above_upper"), "hinge",
                {"joint 'hinge'", "limit lower = 1.62 is greater than upper = 0.384"}},
        BadCase{broken("axis_not_z"), "hinge", {"joint 'hinge'", "revolute axis (0 1 1) is not along ±z"}},
        BadCase{broken("axis_missing"), "hinge", {"joint 'hinge'", "revolute axis (1 0 0) is not along ±z"}},
        BadCase{broken("prismatic_axis_z"), "hinge", {"joint 'hinge'", "prismatic axis (1 0 0.5) has a z component"}},
        BadCase{broken("missing_child_link"), "hinge", {"invalid URDF", "flap", "hinge"}},
        BadCase{broken("missing_inertial"), "hinge", {"link 'leaflet'", "joint 'hinge'", "has no <inertial>"}},
        BadCase{broken("zero_mass"), "hinge", {"link 'leaflet'", "mass = 0 kg/m must be positive"}},
        BadCase{broken("zero_inertia"), "", {"link 'leaflet'", "inertia izz = 0 kg m^2/m must be positive"}},
        BadCase{broken("negative_inertia"), "hinge", {"link 'leaflet'", "inertia izz = -1e-7 kg m^2/m must be positive"}},
        // Values urdfdom reads as 0 are reported as the file writes them (was "mass = 0 kg/m
        // must be positive" for all three, and "izz = 0" for a bad ixy).
        BadCase{broken("nan_mass"), "hinge", {"link 'leaflet'", ": mass = nan kg/m is not finite"}},
        BadCase{broken("inf_mass"), "hinge", {"link 'leaflet'", ": mass = inf kg/m is not finite"}},
        BadCase{broken("text_mass"), "hinge", {"link 'leaflet'", ": mass = 'abc' is not a number (kg/m)"}},
        BadCase{broken("nan_izz"), "hinge", {"link 'leaflet'", ": inertia izz = nan kg m^2/m is not finite"}},
        BadCase{broken("inf_ixy"), "hinge", {"link 'leaflet'", ": inertia ixy = inf kg m^2/m is not finite"}},
        // Was accepted: a moment of inertia cannot be negative, even one a 2D body does not use.
        BadCase{broken("negative_ixx"), "hinge", {"link 'leaflet'", ": inertia ixx = -1 kg m^2/m must be >= 0"}},
        BadCase{broken("infinite_box"), "hinge",
                {"link 'leaflet'", ": collision box size = '0.001 inf 1' is not three finite numbers"}},
        // Was accepted (urdfdom kept one of the two joints): one parent joint per link.
        BadCase{broken("two_parent_joints"), "hinge",
                {"link 'leaflet' is the child of two joints, 'hinge' and 'hinge2' (a link has one parent joint)"}},
        // Were accepted (scripts/mutation_campaign.py): numbers no body has. mass = 1e300 ran
        // into the 30 s timeout of a two-step run, izz = 1e300 failed it on a non-finite residual.
        BadCase{broken("indefinite_inertia"), "hinge",
                {"link 'leaflet'", ": the inertia tensor (ixx ... izz) is not positive semi-definite (eigenvalue -1e-05 "
                                   "kg m^2/m): no body has it"}},
        BadCase{broken("huge_mass"), "hinge",
                {"link 'leaflet'", ": mass = 1e+300 kg/m is more than its collision box (0.022 m x 0.001 m) holds of the "
                                   "densest solid (osmium, 22590 kg/m^3): 0.49698 kg/m"}},
        BadCase{broken("huge_izz"), "hinge",
                {"link 'leaflet'", ": inertia izz = 1e+300 kg m^2/m is more than its mass can have about its centre "
                                   "inside its collision box, m (l^2 + t^2) = 1.1737e-05"}},
        BadCase{broken("huge_limit"), "hinge",
                {"joint 'hinge'", ": limits [0.384, 1e+300] rad span more than a turn (2 pi): a joint that turns round "
                                  "has no stops"}},
        BadCase{broken("missing_collision"), "hinge", {"link 'leaflet'", "has no <collision> shape"}},
        BadCase{broken("cylinder_collision"), "hinge", {"link 'leaflet'", "collision geometry is not a <box> or a <mesh>"}},
        BadCase{broken("missing_shape"), "hinge", {"link 'leaflet'", "collision mesh 'no_such_leaflet.brep' not found"}},
        BadCase{broken("url_shape"), "hinge", {"link 'leaflet'", "must be a file path", "not a URL"}},
        BadCase{broken("stl_shape"), "hinge", {"link 'leaflet'", "is not a .brep or .step shape"}},
        // Read past its end by TinyXML (fuzz_urdf): a file that ends inside a UTF-8 character.
        BadCase{broken("invalid_utf8"), "hinge", {"invalid_utf8.urdf: byte 141 is not UTF-8 text"}},
        BadCase{broken("initial_outside"), "hinge",
                {"joint 'hinge'", "valvefsi_initial = 0.2 is outside the limits [0.384, 1.62]"}},
        BadCase{broken("origin_out_of_plane"), "hinge", {"joint 'hinge'", "origin is rotated out of the x-y plane"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file.stem().string() + (info.param.joint == "flap" ? "_no_joint" : "");
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });
