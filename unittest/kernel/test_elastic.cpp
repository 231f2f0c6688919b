// Elastic constants of the three kinematic modes against hand formulas, and the wave speeds
// against the published table.
#include "kernel/material/elastic.h"

#include <gtest/gtest.h>

#include <string>

using mps::elastic_constants;
using mps::Kinematics;

namespace {

struct Metal {
  const char *name;
  double E, nu, rho;
  double c_bar, c_p_3d, c_p_plane_stress, c_s; // published table, m/s
};

const Metal copper{"Cu", 124e9, 0.34, 8960, 3720, 4615, 3956, 2272};
const Metal titanium{"CP-Ti", 105e9, 0.34, 4510, 4825, 5986, 5131, 2947};

void expect_rel(double value, double expected, double rel, const std::string &what)
{
  EXPECT_NEAR(value, expected, rel * std::fabs(expected)) << what;
}

void check_table(const Metal &m)
{
  const double tol = 5e-4; // 0.05 %
  const auto ps = elastic_constants(m.E, m.nu, m.rho, Kinematics::plane_stress);
  const auto pe = elastic_constants(m.E, m.nu, m.rho, Kinematics::plane_strain);
  const auto td = elastic_constants(m.E, m.nu, m.rho, Kinematics::three_d);
  const std::string n = m.name;
  for (const auto &c : {ps, pe, td}) {
    expect_rel(c.c_bar, m.c_bar, tol, n + " c_bar");
    expect_rel(c.c_s, m.c_s, tol, n + " c_S");
  }
  expect_rel(pe.c_p, m.c_p_3d, tol, n + " c_P plane strain");
  expect_rel(td.c_p, m.c_p_3d, tol, n + " c_P 3d");
  expect_rel(ps.c_p, m.c_p_plane_stress, tol, n + " c_P plane stress");
}

} // namespace

TEST(ElasticConstants, PlaneStressHandFormulas)
{
  const double E = 124e9, nu = 0.34;
  const auto c = elastic_constants(E, nu, 8960, Kinematics::plane_stress);
  expect_rel(c.mu, E / (2 * (1 + nu)), 1e-14, "mu");
  expect_rel(c.lambda, nu * E / (1 - nu * nu), 1e-14, "lambda* = nu E / (1 - nu^2)");
  // 2D bulk modulus of the plane-stress law: E / (2 (1 - nu)) = lambda* + mu
  expect_rel(c.bulk, E / (2 * (1 - nu)), 1e-14, "bulk");
  expect_rel(c.bulk, c.lambda + c.mu, 1e-14, "bulk = lambda + 2 mu / 2");
}

TEST(ElasticConstants, PlaneStrainHandFormulas)
{
  const double E = 124e9, nu = 0.34;
  const auto c = elastic_constants(E, nu, 8960, Kinematics::plane_strain);
  expect_rel(c.mu, E / (2 * (1 + nu)), 1e-14, "mu");
  expect_rel(c.lambda, nu * E / ((1 + nu) * (1 - 2 * nu)), 1e-14, "lambda");
  // The law is 3D (eps_zz = 0), so this is the 3D bulk modulus E / (3 (1 - 2 nu)).
  expect_rel(c.bulk, E / (3 * (1 - 2 * nu)), 1e-14, "bulk");
  expect_rel(c.bulk, c.lambda + 2 * c.mu / 3, 1e-14, "bulk = lambda + 2 mu / 3");
}

TEST(ElasticConstants, ThreeDHandFormulas)
{
  const double E = 105e9, nu = 0.34;
  const auto c = elastic_constants(E, nu, 4510, Kinematics::three_d);
  expect_rel(c.mu, E / (2 * (1 + nu)), 1e-14, "mu");
  expect_rel(c.lambda, nu * E / ((1 + nu) * (1 - 2 * nu)), 1e-14, "lambda");
  expect_rel(c.bulk, E / (3 * (1 - 2 * nu)), 1e-14, "bulk");
  expect_rel(c.c_p, std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * 4510)), 1e-14, "c_P");
}

TEST(ElasticConstants, PlaneStressLambdaIsTheCondensedThreeDLambda)
{
  // lambda* = 2 lambda mu / (lambda + 2 mu): eliminating sigma_zz = 0 from the 3D law.
  for (double nu : {0.0, 0.2, 0.34, 0.49}) {
    const auto ps = elastic_constants(1e9, nu, 1000, Kinematics::plane_stress);
    const auto td = elastic_constants(1e9, nu, 1000, Kinematics::three_d);
    EXPECT_NEAR(ps.lambda, 2 * td.lambda * td.mu / (td.lambda + 2 * td.mu), 1e-13 * td.mu)
        << "nu = " << nu;
    EXPECT_EQ(ps.mu, td.mu);
  }
}

TEST(ElasticConstants, Dimensions)
{
  EXPECT_EQ(mps::law_dimension(Kinematics::plane_stress), 2);
  EXPECT_EQ(mps::law_dimension(Kinematics::plane_strain), 3);
  EXPECT_EQ(mps::law_dimension(Kinematics::three_d), 3);
  EXPECT_EQ(mps::space_dimension(Kinematics::plane_stress), 2);
  EXPECT_EQ(mps::space_dimension(Kinematics::plane_strain), 2);
  EXPECT_EQ(mps::space_dimension(Kinematics::three_d), 3);
  EXPECT_STREQ(mps::kinematics_name(Kinematics::plane_stress), "plane_stress");
  EXPECT_STREQ(mps::kinematics_name(Kinematics::plane_strain), "plane_strain");
  EXPECT_STREQ(mps::kinematics_name(Kinematics::three_d), "3d");
}

TEST(WaveSpeeds, CopperTable)
{
  check_table(copper);
}
TEST(WaveSpeeds, TitaniumTable)
{
  check_table(titanium);
}
