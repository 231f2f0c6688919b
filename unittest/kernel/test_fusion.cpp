// Melting (fusion.h) and the molten material point (material_law.h): the enthalpy path through
// the melting temperature and back, and the strength a molten point keeps (none, but its melt's
// viscosity).
#include "kernel/material/fusion.h"
#include "kernel/material/material_point.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using mps::Mat;

constexpr mps::Fusion fusion{1000.0, 1e6, 2e8}; // T_m 1000 K, rho c_p 1e6, rho L 2e8 J/m^3

// 40 equal heat inputs carry a point from 900 K through melting to 1100 K: the temperature
// stays at T_m while it melts, the enthalpy adds up, and taking the heat out again solidifies
// it back to where it started.
TEST(Fusion, MeltsAtTheMeltingTemperatureAndSolidifiesBack)
{
  double T = 900.0, f = 0.0;
  const double h0 = fusion.enthalpy(T, f);
  int melting = 0;
  for (int k = 0; k < 40; k++) {
    fusion.add_heat(1e7, T, f);
    if (f > 0.0 && f < 1.0) {
      EXPECT_EQ(T, 1000.0);
      ++melting;
    }
    EXPECT_NEAR(fusion.enthalpy(T, f), h0 + (k + 1) * 1e7, 1e-6);
  }
  EXPECT_EQ(melting, 19); // 2e8 of latent heat in steps of 1e7
  EXPECT_EQ(f, 1.0);
  EXPECT_NEAR(T, 1100.0, 1e-9);
  for (int k = 0; k < 40; k++) fusion.add_heat(-1e7, T, f);
  EXPECT_EQ(f, 0.0);
  EXPECT_NEAR(T, 900.0, 1e-9);
}

TEST(Fusion, WithoutLatentHeatAPointIsMoltenAboveTm)
{
  const mps::Fusion sudden{1000.0, 1e6, 0.0};
  double T = 990.0, f = 0.0;
  sudden.add_heat(2e7, T, f);
  EXPECT_EQ(f, 1.0);
  EXPECT_NEAR(T, 1010.0, 1e-9);
  sudden.add_heat(-2e7, T, f);
  EXPECT_EQ(f, 0.0);
  EXPECT_NEAR(T, 990.0, 1e-9);
}

TEST(Fusion, WithoutMeltingTemperatureHeatOnlyHeats)
{
  const mps::Fusion none{0.0, 1e6, 2e8};
  EXPECT_FALSE(none.melts());
  double T = 3000.0, f = 0.0;
  none.add_heat(1e8, T, f);
  EXPECT_EQ(f, 0.0);
  EXPECT_NEAR(T, 3100.0, 1e-9);
}

// copper-like constants, a tabulated curve (no thermal softening of its own) and a melt
mps::MaterialLaw melting_law(double viscosity)
{
  mps::MaterialLaw law;
  law.data.density = 8960;
  law.data.youngs = 124e9;
  law.data.poisson = 0.34;
  law.data.specific_heat = 385;
  law.data.melting_temperature = 1356;
  law.data.latent_heat = 209e3;
  law.data.melt_viscosity = viscosity;
  law.elastic = mps::elastic_constants(124e9, 0.34, 8960, mps::Kinematics::three_d);
  law.hardening = mps::CurveHardening({{0.0005, 62e6}, {0.2, 200e6}}, 124e9);
  return law;
}

void fresh_state(double *s, double T, double f)
{
  for (int k = 0; k < mps::plastic::size; k++) s[k] = 0.0;
  s[0] = s[1] = s[2] = 1.0; // C_p^-1 = I
  s[mps::plastic::temperature] = T;
  s[mps::plastic::melt] = f;
}

// A point half molten keeps half the solid's flow stress; a fully molten one none.
TEST(MoltenPoint, KeepsTheSolidFractionOfTheFlowStress)
{
  const auto law = melting_law(0.0);
  double s[mps::plastic::size];
  for (double f : {0.0, 0.5, 1.0}) {
    fresh_state(s, 1356.0, f);
    double sy, dsy;
    law.with_flow(s, 1e-9, [&](const auto &flow) { flow(0.0, sy, dsy); });
    EXPECT_DOUBLE_EQ(sy, (1.0 - f) * 62e6) << "molten fraction " << f;
  }
}

// Without viscosity a molten point carries only its pressure, K ln J, whatever the shear.
TEST(MoltenPoint, CarriesPressureButNoShear)
{
  const auto law = melting_law(0.0);
  double s[mps::plastic::size], t[mps::plastic::size];
  fresh_state(s, 1400.0, 1.0);
  Mat<3> F = Mat<3>::identity();
  F.a[0][1] = 0.05;                            // shear
  F.a[2][2] = 0.99;                            // and compression
  const double lnJ = std::log(determinant(F)); // J = 0.99
  const auto r = mps::material_point<true>(law, F, s, t, 1e-9, 1e-9);
  ASSERT_TRUE(r.ok);
  const double p = law.elastic.bulk * lnJ;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      EXPECT_NEAR(r.tau.a[a][b], a == b ? p : 0.0, 1e-9 * std::fabs(p)) << a << b;
  EXPECT_EQ(t[mps::plastic::melt], 1.0);
}

// Sheared at a constant rate, a molten point relaxes (a Maxwell fluid, time eta / mu) to the
// Newtonian stress tau_xy = eta gamma_dot, and the viscous work heats it.
TEST(MoltenPoint, SteadyShearGivesTheViscousStress)
{
  const double eta = 1e3, rate = 1e3, dt = 1e-9; // eta / mu = 21 steps
  const auto law = melting_law(eta);
  double s[mps::plastic::size], t[mps::plastic::size];
  fresh_state(s, 1400.0, 1.0);
  Mat<3> F = Mat<3>::identity();
  mps::MaterialPointResult r{};
  for (int n = 1; n <= 600; n++) {
    F.a[0][1] = rate * dt * n;
    r = mps::material_point<true>(law, F, s, t, dt, 1e-9);
    ASSERT_TRUE(r.ok);
    for (int k = 0; k < mps::plastic::size; k++) s[k] = t[k];
  }
  EXPECT_NEAR(r.tau.a[0][1], eta * rate, 1e-3 * eta * rate);
  EXPECT_GT(s[mps::plastic::work], 0.0);
  EXPECT_GT(s[mps::plastic::temperature], 1400.0);
}

// Plastic work that heats a solid point past T_m melts it there, taking the latent heat.
TEST(MoltenPoint, PlasticWorkMeltsAPointAtTm)
{
  const auto law = melting_law(0.0);
  const auto fu = law.fusion();
  double s[mps::plastic::size], t[mps::plastic::size];
  fresh_state(s, 1350.0, 0.0);
  const double work = 100e6 * 0.5; // sigma_y dalpha, J/m^3
  law.heat(s, t, 100e6, 0.5, 1e-9, 1e-9);
  EXPECT_EQ(t[mps::plastic::temperature], 1356.0);
  const double f = (0.9 * work - fu.rho_cp * 6.0) / fu.rho_L;
  EXPECT_NEAR(t[mps::plastic::melt], f, 1e-12);
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 1.0);
}

} // namespace
