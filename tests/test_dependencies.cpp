// The two dependencies found now but used by later physics (stops and contact with Ipopt,
// hinges from URDF) are wired correctly: headers compile with the flags CMake gives them,
// the libraries link, and each solves or parses a small problem with a known answer.

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <urdf_parser/urdf_parser.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace Ipopt;

namespace {

// min (x0 − 1)² + (x1 − 2)²  subject to  x0 + x1 ≤ 2,  x0 ≥ 0.8:
// both are active. The projection onto the line alone, (0.5, 1.5), violates the bound, so
// x = (0.8, 1.2); KKT: ∇f = (−0.4, −1.6) = −λ (1, 1) + z (1, 0) gives λ = 1.6, z = 1.2.
class ProjectionProblem : public TNLP {
 public:
  double x[2] = {0, 0}, lambda = 0;
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = 2, m = 1, nnz_jac = 2, nnz_h = 2, style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    xl[0] = 0.8, xu[0] = 1e19, xl[1] = -1e19, xu[1] = 1e19;
    gl[0] = -1e19, gu[0] = 2;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    x0[0] = 1, x0[1] = 0;
    return true;
  }
  bool eval_f(Index, const Number* v, bool, Number& f) override {
    f = std::pow(v[0] - 1, 2) + std::pow(v[1] - 2, 2);
    return true;
  }
  bool eval_grad_f(Index, const Number* v, bool, Number* g) override {
    g[0] = 2 * (v[0] - 1), g[1] = 2 * (v[1] - 2);
    return true;
  }
  bool eval_g(Index, const Number* v, bool, Index, Number* g) override {
    g[0] = v[0] + v[1];
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* r, Index* c, Number* val) override {
    if (val) val[0] = 1, val[1] = 1;
    else r[0] = 0, c[0] = 0, r[1] = 0, c[1] = 1;
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number s, Index, const Number*, bool, Index, Index* r, Index* c,
              Number* val) override {
    if (val) val[0] = 2 * s, val[1] = 2 * s;
    else r[0] = 0, c[0] = 0, r[1] = 1, c[1] = 1;
    return true;
  }
  void finalize_solution(SolverReturn, Index, const Number* v, const Number*, const Number*, Index, const Number*,
                         const Number* lam, Number, const IpoptData*, IpoptCalculatedQuantities*) override {
    x[0] = v[0], x[1] = v[1], lambda = lam[0];
  }
};

}  // namespace

TEST(Dependencies, IpoptSolvesAnActiveInequalityExactly) {
  SmartPtr<ProjectionProblem> nlp = new ProjectionProblem;
  SmartPtr<IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  ASSERT_EQ(app->Initialize(), Solve_Succeeded);
  ASSERT_EQ(app->OptimizeTNLP(nlp), Solve_Succeeded);
  EXPECT_NEAR(nlp->x[0], 0.8, 1e-7);
  EXPECT_NEAR(nlp->x[1], 1.2, 1e-7);
  EXPECT_NEAR(nlp->lambda, 1.6, 1e-6);
}

TEST(Dependencies, UrdfdomReadsARevoluteHingeWithLimits) {
  const char* xml = R"(<robot name="valve">
    <link name="wall"/>
    <link name="leaflet">
      <inertial><mass value="0.0242"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="3.9e-6"/></inertial>
      <collision><geometry><box size="0.022 0.001 1"/></geometry></collision>
    </link>
    <joint name="hinge" type="revolute">
      <parent link="wall"/><child link="leaflet"/>
      <origin xyz="0 0.02 0"/><axis xyz="0 0 1"/>
      <limit lower="0.384" upper="1.6" effort="0" velocity="0"/>
    </joint>
  </robot>)";
  const auto model = urdf::parseURDF(xml);
  ASSERT_TRUE(model);
  const auto joint = model->getJoint("hinge");
  ASSERT_TRUE(joint);
  EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
  EXPECT_DOUBLE_EQ(joint->limits->lower, 0.384);
  EXPECT_DOUBLE_EQ(joint->limits->upper, 1.6);
  EXPECT_DOUBLE_EQ(joint->axis.z, 1.0);
  EXPECT_DOUBLE_EQ(joint->parent_to_joint_origin_transform.position.y, 0.02);
  EXPECT_DOUBLE_EQ(model->getLink("leaflet")->inertial->izz, 3.9e-6);
  EXPECT_FALSE(urdf::parseURDF("<robot name='x'><joint name='j' type='revolute'/></robot>"));
}
