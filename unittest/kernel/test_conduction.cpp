// The conduction kernel (src/kernel/interaction/conduction.h): the MPS Laplacian written as pair
// conductances is exact for quadratic fields inside square and cubic lattices, the conductance
// stays bounded as particles close in, and the sub-step count keeps the update monotone.

#include "kernel/interaction/conduction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

struct Neighbour {
  double dx[3];
  double r;
};

// the neighbours of the origin within re on a square (d = 2) or cubic (d = 3) lattice of spacing l
std::vector<Neighbour> lattice(int d, double l, double re)
{
  std::vector<Neighbour> out;
  const int m = static_cast<int>(std::ceil(re / l));
  for (int i = -m; i <= m; i++)
    for (int j = -m; j <= m; j++)
      for (int k = (d == 3 ? -m : 0); k <= (d == 3 ? m : 0); k++) {
        if (i == 0 && j == 0 && k == 0) continue;
        Neighbour n{{i * l, j * l, k * l}, 0.0};
        n.r = std::sqrt(n.dx[0] * n.dx[0] + n.dx[1] * n.dx[1] + n.dx[2] * n.dx[2]);
        if (n.r < re) out.push_back(n);
      }
  return out;
}

// k lap T at the origin as sum_j G_ij (T_j - T_i) / V for T = a x^2 + b y^2 + c z^2 + linear
double laplacian(int d, double re_factor)
{
  const double l = 1e-3, re = re_factor * l, k = 50.0, V = std::pow(l, d);
  const auto nb = lattice(d, l, re);
  double n0 = 0.0, second = 0.0;
  for (const auto &n : nb) {
    const double w = mps::conduction_weight(n.r, re);
    n0 += w;
    second += w * n.r * n.r;
  }
  const double lambda = second / n0;
  auto T = [&](const double *x) {
    return 300.0 + 2.0 * x[0] - 5.0 * x[1] + 0.5 * x[2] + 3e6 * x[0] * x[0] + 1e6 * x[1] * x[1] +
           (d == 3 ? 2e6 * x[2] * x[2] : 0.0);
  };
  const double origin[3] = {0, 0, 0};
  double q = 0.0;
  for (const auto &n : nb) {
    const double G = mps::conductance(k, mps::conduction_weight(n.r, re), V, n0, lambda, d);
    q += G * (T(n.dx) - T(origin));
  }
  return q / (k * V);
}

TEST(Conduction, LaplacianIsExactForQuadraticsOnSquareAndCubicLattices)
{
  for (double re : {1.5, 2.1, 3.1}) {
    EXPECT_NEAR(laplacian(2, re), 2 * 3e6 + 2 * 1e6, 1e-9 * 8e6) << "re " << re;
    EXPECT_NEAR(laplacian(3, re), 2 * 3e6 + 2 * 1e6 + 2 * 2e6, 1e-9 * 12e6) << "re " << re;
  }
}

// Particles squeezed together exchange heat at a bounded rate: the cubic weight is finite at 0.
TEST(Conduction, ConductanceIsBoundedAsParticlesCoincide)
{
  const double re = 1.5e-3, V = 1e-9;
  const double at_l0 = mps::conductance(400, mps::conduction_weight(1e-3, re), V, 1.0, 1e-6, 3);
  const double at_0 = mps::conductance(400, mps::conduction_weight(0.0, re), V, 1.0, 1e-6, 3);
  EXPECT_TRUE(std::isfinite(at_0));
  EXPECT_NEAR(at_0 / at_l0, 27.0, 1e-9); // (1 - 0)^3 / (1 - 1/1.5)^3
  EXPECT_EQ(mps::conductance(400, mps::conduction_weight(re, re), V, 1.0, 1e-6, 3), 0.0);
}

TEST(Conduction, SeriesAndContactConductivities)
{
  EXPECT_DOUBLE_EQ(mps::series_conductivity(400, 400), 400);
  EXPECT_DOUBLE_EQ(mps::series_conductivity(100, 25), 40); // two half-spacings in series
  EXPECT_EQ(mps::series_conductivity(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(mps::contact_conductivity(1e6, 2e-6), 2.0);
}

// dt sum_j G_ij / C_i <= 1/2 per sub-step: no mode grows or changes sign
TEST(Conduction, SubstepsKeepTheUpdateMonotone)
{
  EXPECT_EQ(mps::conduction_substeps(1e-9, 0.0), 1);
  EXPECT_EQ(mps::conduction_substeps(1e-9, 5e8), 1);
  EXPECT_EQ(mps::conduction_substeps(1e-9, 1e9), 2);
  EXPECT_EQ(mps::conduction_substeps(1e-9, 1e10), 20);
  // two particles of equal capacity: the sub-stepped update never overshoots the mean (with
  // dt sum G / C = 1 per sub-step they would swap temperatures)
  const double G = 3.0, C = 1.0, dt = 1.0;
  const int n = mps::conduction_substeps(dt, G / C);
  double a = 400.0, b = 300.0;
  for (int s = 0; s < n; s++) {
    const double q = G * (b - a) * dt / n;
    a += q / C;
    b -= q / C;
  }
  EXPECT_GE(a, 350.0 - 1e-12);
  EXPECT_LE(b, 350.0 + 1e-12);
  EXPECT_DOUBLE_EQ(a + b, 700.0);
}

} // namespace
