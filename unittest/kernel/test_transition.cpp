// The correction of transition.h on a small 2D composite, a fine zone (spacing 1) beside a coarse
// one (spacing 2), families of every partner within 1.5 times the larger spacing of the pair:
// the uncorrected uniform-stress residual is large at the change; Jacobi sweeps of the
// correction's system make it vanish on the constrained particles; the corrected gradient stays
// exact on linear fields; and the pair forces of tensor.h plus the correction's are minus the
// gradient of E = sum_i V_i W(F_i) with the corrected F (central finite differences).
#include "lattice.h"

#include "kernel/discretisation/family_loops.h"
#include "kernel/discretisation/transition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace mps_test;

namespace {

struct Composite {
  std::vector<Point<2>> X;
  std::vector<double> V, l;
  std::vector<Family<2>> fam;
  std::vector<Mat<2>> A;
  std::vector<mps::TransitionMoments<2>> mom;
};

Composite composite()
{
  Composite c;
  for (int ix = 0; ix < 12; ix++)
    for (int iy = 0; iy < 12; iy++) {
      c.X.push_back(Point<2>{{ix + 0.5, iy + 0.5}});
      c.V.push_back(1.0);
      c.l.push_back(1.0);
    }
  for (int ix = 0; ix < 6; ix++)
    for (int iy = 0; iy < 6; iy++) {
      c.X.push_back(Point<2>{{12.0 + 2.0 * ix + 1.0, 2.0 * iy + 1.0}});
      c.V.push_back(4.0);
      c.l.push_back(2.0);
    }
  const std::size_t n = c.X.size();
  c.fam.resize(n);
  for (std::size_t i = 0; i < n; i++) {
    std::vector<std::size_t> js;
    for (std::size_t j = 0; j < n; j++) {
      const double re = 1.5 * std::max(c.l[i], c.l[j]);
      const double dx = c.X[j][0] - c.X[i][0], dy = c.X[j][1] - c.X[i][1];
      if (j != i && dx * dx + dy * dy < re * re) js.push_back(j);
    }
    Family<2> &f = c.fam[i];
    f.j = js;
    f.X = make_rows<2>(js.size());
    f.w.resize(js.size());
    for (std::size_t m = 0; m < js.size(); m++) {
      const double re = 1.5 * std::max(c.l[i], c.l[js[m]]);
      f.X[m][0] = c.X[js[m]][0] - c.X[i][0];
      f.X[m][1] = c.X[js[m]][1] - c.X[i][1];
      f.w[m] = mps::weight(mps::WeightKind::standard, std::hypot(f.X[m][0], f.X[m][1]), re);
    }
  }
  return c;
}

// the constrained particles: within 5 spacings of the change, 3 or more from every face
bool constrained(const Composite &c, std::size_t i)
{
  const double x = c.X[i][0], y = c.X[i][1];
  return std::fabs(x - 12.0) < 5.0 && x > 3.0 && x < 21.0 && y > 3.0 && y < 9.0;
}

struct Fixture {
  Composite c = composite();
  Cache<2> cache{c.fam, c.X};
  std::vector<const double *> rows;
  mps::Positions<false> pos = cache.positions(c.X, rows);
  Rows<3> crow, brow;
  std::vector<double> r_before, r_after; // |r_i| on the constrained particles

  Fixture() : crow(new double[c.X.size()][3]()), brow(new double[c.X.size()][3]())
  {
    const std::size_t n = c.X.size();
    c.A.resize(n);
    c.mom.resize(n);
    for (std::size_t i = 0; i < n; i++) {
      EXPECT_TRUE(mps::shape_inverse(c.fam[i].nb(), c.A[i]));
      c.mom[i] = mps::transition_moments<2>(cache.view(), pos, static_cast<int>(i), c.A[i]);
      crow[i][0] = c.mom[i].c[0];
      crow[i][1] = c.mom[i].c[1];
    }
    auto shape = [&](int j) { return c.A[j]; };
    std::vector<mps::Vec<2>> r0(n), next(n);
    for (std::size_t i = 0; i < n; i++)
      r0[i] = mps::uniform_stress_residual<2>(cache.view(), pos, static_cast<int>(i), c.V.data(),
                                              shape);
    for (int sweep = 0; sweep < 20000; sweep++) {
      double change = 0.0;
      for (std::size_t i = 0; i < n; i++) {
        if (!constrained(c, i)) continue;
        const auto s = mps::transition_coupling<2>(cache.view(), pos, static_cast<int>(i),
                                                   c.V.data(), cptr(), bptr());
        for (int a = 0; a < 2; a++) {
          next[i][a] = (s[a] - r0[i][a]) / (c.V[i] * c.mom[i].sigma);
          change = std::max(change, std::fabs(next[i][a] - brow[i][a]));
        }
      }
      for (std::size_t i = 0; i < n; i++)
        if (constrained(c, i))
          for (int a = 0; a < 2; a++) brow[i][a] = next[i][a];
      if (change < 1e-15) break;
    }
    for (std::size_t i = 0; i < n; i++) {
      if (!constrained(c, i)) continue;
      const auto s = mps::transition_coupling<2>(cache.view(), pos, static_cast<int>(i), c.V.data(),
                                                 cptr(), bptr());
      double a2 = 0.0, b2 = 0.0;
      for (int a = 0; a < 2; a++) {
        const double r = r0[i][a] + c.V[i] * c.mom[i].sigma * brow[i][a] - s[a];
        a2 += r * r;
        b2 += r0[i][a] * r0[i][a];
      }
      r_before.push_back(std::sqrt(b2));
      r_after.push_back(std::sqrt(a2));
    }
  }
  std::vector<double *> cp, bp;
  const double *const *cptr()
  {
    cp.clear();
    for (std::size_t i = 0; i < c.X.size(); i++) cp.push_back(crow[i]);
    return cp.data();
  }
  const double *const *bptr()
  {
    bp.clear();
    for (std::size_t i = 0; i < c.X.size(); i++) bp.push_back(brow[i]);
    return bp.data();
  }

  // the corrected F of every particle at positions x
  std::vector<Mat<2>> gradients(const std::vector<Point<2>> &x)
  {
    std::vector<const double *> xr;
    for (const auto &p : x) xr.push_back(p.v);
    mps::Positions<false> now{xr.data(), pos.x0, nullptr, nullptr};
    std::vector<Mat<2>> F(x.size());
    for (std::size_t i = 0; i < x.size(); i++) {
      double s;
      const Mat<2> G = mps::tensor_gather<2, false>(cache.view(), now, static_cast<int>(i), s);
      const Mat<2> Fls = G * c.A[i];
      mps::Vec<2> b{{brow[i][0], brow[i][1]}};
      F[i] = mps::corrected_gradient<2>(
          Fls, mps::nonaffine_moment<2>(cache.view(), now, static_cast<int>(i), Fls, c.mom[i].m),
          b);
    }
    return F;
  }
  // E = sum_i V_i |F_i|^2 / 2 (P = F)
  double energy(const std::vector<Point<2>> &x)
  {
    double e = 0.0;
    const auto F = gradients(x);
    for (std::size_t i = 0; i < x.size(); i++)
      e += 0.5 * c.V[i] * mps::trace(F[i] * mps::transpose(F[i]));
    return e;
  }
  // the pair forces of tensor.h (no hourglass penalty) and of the correction, with P = F
  std::vector<Point<2>> forces(const std::vector<Point<2>> &x)
  {
    const std::size_t n = x.size();
    const auto F = gradients(x);
    std::vector<const double *> xr;
    for (const auto &p : x) xr.push_back(p.v);
    mps::Positions<false> now{xr.data(), pos.x0, nullptr, nullptr};
    Rows<5> coef(new double[n][5]());
    Rows<3> beta(new double[n][3]());
    std::vector<const double *> coefp, betap;
    for (std::size_t i = 0; i < n; i++) {
      const auto t = mps::tensor_coefficients<2>(F[i], F[i], c.A[i], c.V[i], 0.0);
      mps::store_tensor_coefficients<2>(t, coef[i]);
      for (int a = 0; a < 2; a++)
        beta[i][a] = c.V[i] * (F[i][a][0] * brow[i][0] + F[i][a][1] * brow[i][1]);
      coefp.push_back(coef[i]);
      betap.push_back(beta[i]);
    }
    Rows<2> f(new double[n][2]());
    std::vector<double *> fp;
    for (std::size_t i = 0; i < n; i++) fp.push_back(f[i]);
    auto none = [](int) { return false; };
    auto all = [](int) { return true; };
    auto ignore = [](int, const double *, const double *) {};
    mps::tensor_forces<2, false>(static_cast<int>(n), cache.view(), now, coefp.data(), fp.data(),
                                 none, ignore);
    mps::transition_forces<2, false>(static_cast<int>(n), cache.view(), now, betap.data(), cptr(),
                                     fp.data(), all, ignore);
    std::vector<Point<2>> out(n);
    for (std::size_t i = 0; i < n; i++) out[i] = Point<2>{{f[i][0], f[i][1]}};
    return out;
  }
};

TEST(Transition, JacobiSweepsZeroTheUniformStressResidualOfTheConstrainedParticles)
{
  Fixture fx;
  ASSERT_FALSE(fx.r_before.empty());
  double before = 0.0, after = 0.0;
  for (std::size_t k = 0; k < fx.r_before.size(); k++) {
    before = std::max(before, fx.r_before[k]);
    after = std::max(after, fx.r_after[k]);
  }
  EXPECT_GT(before, 0.5); // the change is not consistent without the correction
  EXPECT_LT(after, 1e-12);
}

TEST(Transition, SigmaIsTheSumOfWeightsOnASymmetricFamily)
{
  Fixture fx;
  // a fine particle deep in the fine zone: m = 0, sigma = sum_j w
  for (std::size_t i = 0; i < fx.c.X.size(); i++) {
    const double x = fx.c.X[i][0], y = fx.c.X[i][1];
    EXPECT_GE(fx.c.mom[i].sigma, -1e-12 * fx.c.mom[i].sum_w) << "particle " << i;
    if (x > 3.0 && x < 8.0 && y > 3.0 && y < 9.0) {
      EXPECT_NEAR(fx.c.mom[i].m[0], 0.0, 1e-14);
      EXPECT_NEAR(fx.c.mom[i].m[1], 0.0, 1e-14);
      EXPECT_NEAR(fx.c.mom[i].sigma, fx.c.mom[i].sum_w, 1e-13);
    }
  }
}

TEST(Transition, CorrectedGradientIsExactOnLinearFields)
{
  Fixture fx;
  const Mat<2> F{{{1.07, -0.21}, {0.13, 0.94}}};
  std::vector<Point<2>> x(fx.c.X.size());
  for (std::size_t i = 0; i < x.size(); i++)
    for (int a = 0; a < 2; a++) x[i][a] = F[a][0] * fx.c.X[i][0] + F[a][1] * fx.c.X[i][1] + 0.3 * a;
  const auto G = fx.gradients(x);
  bool corrected = false;
  for (std::size_t i = 0; i < x.size(); i++) {
    corrected = corrected || fx.brow[i][0] != 0.0 || fx.brow[i][1] != 0.0;
    for (int a = 0; a < 2; a++)
      for (int b = 0; b < 2; b++) EXPECT_NEAR(G[i][a][b], F[a][b], 1e-12) << "particle " << i;
  }
  EXPECT_TRUE(corrected);
}

TEST(Transition, PairForcesAreMinusTheGradientOfTheEnergy)
{
  Fixture fx;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Point<2>> x(fx.c.X);
  for (auto &p : x)
    for (int a = 0; a < 2; a++) p[a] += u(rng);
  const auto f = fx.forces(x);
  const double h = 1e-6;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < x.size(); i++) {
    if (std::fabs(fx.c.X[i][0] - 12.0) > 7.0) continue; // the particles near the change
    for (int a = 0; a < 2; a++) {
      auto xp = x, xm = x;
      xp[i][a] += h;
      xm[i][a] -= h;
      const double g = (fx.energy(xp) - fx.energy(xm)) / (2 * h);
      worst = std::max(worst, std::fabs(f[i][a] + g));
      scale = std::max(scale, std::fabs(g));
    }
  }
  EXPECT_GT(scale, 0.1);
  EXPECT_LT(worst, 1e-6 * scale);
}

} // namespace
