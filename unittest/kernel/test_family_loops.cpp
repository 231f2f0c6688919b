// The family loops of family_loops.h, which the pair style runs over its cache, on small
// clusters: minimum-image reference vectors, the tensor gather exact on affine motion, both
// force passes conserving momentum, honouring skip and reporting every pair to the virial; and
// the named plastic state of plastic_state.h and material_law.h (round trips, elastic steps
// leave the state, plastic work heats by the Taylor-Quinney fraction).
#include "lattice.h"

#include "kernel/material/elastic.h"
#include "kernel/discretisation/family_loops.h"
#include "kernel/material/material_point.h"
#include "kernel/material/plastic_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace mps_test;

namespace {

const double l0 = 1e-3;

TEST(FamilyLoops, PeriodicReferenceVectorsTakeTheMinimumImage)
{
  const double L = 10 * l0;
  const double a[3] = {0.5 * l0, 0.0, 0.0}, b[3] = {9.5 * l0, 0.2 * l0, 0.0};
  const double *x0[2] = {a, b};
  const int periodic[3] = {1, 0, 0};
  const double prd0[3] = {L, L, L};
  mps::Positions<true> pos{x0, x0, periodic, prd0};
  double X[3];
  pos.reference<3>(0, 1, X);
  EXPECT_NEAR(X[0], -l0, 1e-15);
  EXPECT_NEAR(X[1], 0.2 * l0, 1e-15); // y is not periodic
  mps::Positions<false> open{x0, x0, nullptr, nullptr};
  open.reference<3>(0, 1, X);
  EXPECT_NEAR(X[0], 9 * l0, 1e-15);
}

template <int D> std::vector<Point<D>> affine(const Lattice<D> &lat, const Mat<D> &F)
{
  std::vector<Point<D>> x(lat.size());
  for (std::size_t i = 0; i < lat.size(); ++i)
    for (int a = 0; a < D; ++a) {
      x[i][a] = 0.0;
      for (int b = 0; b < D; ++b) x[i][a] += F[a][b] * lat.X[i][b];
    }
  return x;
}

template <int D> void check_affine_gather(const Lattice<D> &lat)
{
  const auto fam = build_families(lat.X, 2.1 * l0);
  const Cache<D> cache(fam, lat.X);
  std::mt19937 rng(3);
  const Mat<D> F = Mat<D>::identity() + random_matrix<D>(rng, 0.2);
  const auto x = affine(lat, F);
  std::vector<const double *> rows;
  const auto pos = cache.positions(x, rows);
  for (std::size_t i = 0; i < lat.size(); ++i) {
    Mat<D> A;
    ASSERT_TRUE(mps::shape_inverse(fam[i].nb(), A));
    double sum_wx2;
    const Mat<D> G = mps::tensor_gather<D, true>(cache.view(), pos, static_cast<int>(i), sum_wx2);
    EXPECT_LT(frobenius(Mat<D>(G * A - F)), 1e-12) << "particle " << i;
    // sum_j w |x_ij|^2 = tr(F K F^T) for an affine motion
    Mat<D> K = Mat<D>::zero();
    for (std::size_t m = 0; m < fam[i].size(); ++m)
      mps::accumulate_outer<D>(K, fam[i].w[m], fam[i].X[m], fam[i].X[m]);
    EXPECT_NEAR(sum_wx2, mps::trace(F * K * mps::transpose(F)), 1e-12 * sum_wx2);
  }
}

// The pair style keeps the partner codes in rows of a fixed stride (the rows of its partner
// IDs, coded in place) beside the compressed rows of the weights: the same families in that
// layout, with the unused tail of each row filled with junk, gather the same F bit for bit.
TEST(FamilyLoops, StridedCodeRowsGatherTheSameAsTheCompressedRow)
{
  const Lattice<2> lat = square_lattice(5, 4, l0);
  const auto fam = build_families(lat.X, 2.1 * l0);
  const Cache<2> cache(fam, lat.X);
  int stride = 0;
  for (const auto &f : fam) stride = std::max(stride, static_cast<int>(f.size()) + 3);
  std::vector<long> rows(lat.size() * stride, -12345);
  for (std::size_t i = 0; i < lat.size(); ++i)
    for (std::size_t m = 0; m < fam[i].size(); ++m) rows[i * stride + m] = fam[i].j[m];
  const mps::FamilyView<double, long> strided{cache.offset.data(), rows.data(), cache.w.data(),
                                              cache.r0.data(), stride};
  std::mt19937 rng(5);
  const Mat<2> F = Mat<2>::identity() + random_matrix<2>(rng, 0.3);
  const auto x = affine(lat, F);
  std::vector<const double *> xrows;
  const auto pos = cache.positions(x, xrows);
  for (std::size_t i = 0; i < lat.size(); ++i) {
    const int n = static_cast<int>(i);
    double s1, s2;
    const Mat<2> a = mps::tensor_gather<2, true>(cache.view(), pos, n, s1);
    const Mat<2> b = mps::tensor_gather<2, true>(strided, pos, n, s2);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_EQ(a[r][c], b[r][c]) << "particle " << i;
    EXPECT_EQ(s1, s2);
    for (int c = cache.offset[i]; c < cache.offset[i + 1]; ++c)
      EXPECT_EQ(strided.code(n, c), cache.view().code(n, c));
  }
}

// The pair style's positions find a partner's row from the first (LAMMPS's 2D arrays are one
// block); on a contiguous block they give the same vectors, bit for bit, as the row pointers,
// the mirror image and the minimum image included.
TEST(FamilyLoops, ContiguousRowsGiveTheSameVectorsAsRowPointers)
{
  const double L = 10 * l0;
  std::vector<double> x0 = {0.5 * l0, 1.0 * l0, 0.0,      9.5 * l0, 0.2 * l0,
                            0.3 * l0, 2.0 * l0, 3.0 * l0, 0.1 * l0};
  std::vector<double> x = x0;
  for (auto &c : x) c *= 1.01;
  const double *rows0[3] = {&x0[0], &x0[3], &x0[6]}, *rows[3] = {&x[0], &x[3], &x[6]};
  const int periodic[3] = {1, 0, 0};
  const double prd0[3] = {L, L, L};
  const mps::Positions<true, true> by_pointer{rows, rows0, periodic, prd0};
  const mps::Positions<true, true, true> by_block{rows, rows0, periodic, prd0};
  for (int code : {1, 2, ~1, ~2, ~0}) {
    double X[3], Y[3], dx[3], dy[3];
    by_pointer.reference<3>(0, code, X);
    by_block.reference<3>(0, code, Y);
    by_pointer.current<3>(0, code, dx);
    by_block.current<3>(0, code, dy);
    for (int a = 0; a < 3; a++) {
      EXPECT_EQ(X[a], Y[a]) << "code " << code << " component " << a;
      EXPECT_EQ(dx[a], dy[a]) << "code " << code << " component " << a;
    }
  }
  // and the coefficient rows of the force loop
  const double coef[2][10] = {{1, 2, 3, 4, 5, 6, 7, 8, 9, 10},
                              {11, 12, 13, 14, 15, 16, 17, 18, 19, 20}};
  const double *coef_rows[2] = {coef[0], coef[1]};
  EXPECT_EQ(by_block.row<10>(coef_rows, 1), coef[1]);
  EXPECT_EQ(by_pointer.row<10>(coef_rows, 1), coef[1]);
}

TEST(FamilyLoops, TensorGatherIsExactOnAffineMotion)
{
  check_affine_gather(jittered(square_lattice(6, 6, l0), 0.15, 5));
  check_affine_gather(jittered(cubic_lattice(4, 4, 4, l0), 0.15, 6));
}

// The stiffness index of a family, l0^2 sum_j w^2 |A X_j|^2: unchanged by a rotation, scaled as
// (1 / lambda^2 + 1) / 2 by an affine squeeze lambda of an isotropic 2D family (A X grows as
// 1 / lambda along the squeeze), and far above the lattice's for a family whose partners nearly
// line up, which no stretch of fref shows.
TEST(FamilyLoops, FamilyStiffnessGrowsWhenTheFamilyIsSqueezedOrLinesUp)
{
  // particle i's index with the partners of fam and the reference positions X
  auto index = [](const std::vector<Family<2>> &fam, const std::vector<Point<2>> &X, int i) {
    const Cache<2> cache(fam, X);
    std::vector<const double *> rows;
    const auto pos = cache.positions(X, rows);
    Mat<3> K, A;
    double sum_w, sum_wr2;
    mps::family_moments(cache.view(), pos, i, K, sum_w, sum_wr2);
    Mat<2> A2 = Mat<2>::zero();
    EXPECT_TRUE(mps::invert(mps::in_plane(K), A2));
    A = mps::embed(A2, 0.0);
    return mps::family_stiffness<2>(cache.view(), pos, i, A, l0);
  };
  const auto lat = square_lattice(9, 9, l0);
  const auto fam = build_families(lat.X, 2.1 * l0);
  const int centre = 40; // (4, 4): an interior particle with a full family
  const double q0 = index(fam, lat.X, centre);
  EXPECT_GT(q0, 0.0);
  Mat<2> R, S = Mat<2>::identity();
  R.a[0][0] = R.a[1][1] = std::cos(0.3);
  R.a[1][0] = std::sin(0.3);
  R.a[0][1] = -R.a[1][0];
  EXPECT_NEAR(index(fam, affine(lat, R), centre), q0, 1e-12 * q0);
  S.a[0][0] = 0.25; // the same partners, squeezed to a quarter along x
  EXPECT_NEAR(index(fam, affine(lat, S), centre) / q0, 0.5 * (16.0 + 1.0), 1e-9);
  // three partners almost on a line (a jet tip of a 2D impact after reference updates)
  const std::vector<Point<2>> tip = {
      {{0.0, 0.0}}, {{l0, 0.0}}, {{-l0, 0.02 * l0}}, {{2 * l0, -0.01 * l0}}};
  EXPECT_GT(index(build_families(tip, 2.1 * l0), tip, 0), 100 * q0);
}

// Random coefficients on a jittered 2D cluster: the forces sum to zero, a skipped particle is
// left alone, and the virial sees every pair once from each end.
template <class Pass> void check_force_pass(int ncoef, Pass &&pass)
{
  const auto lat = jittered(square_lattice(6, 5, l0), 0.1, 9);
  const auto fam = build_families(lat.X, 2.1 * l0);
  const Cache<2> cache(fam, lat.X);
  const std::size_t n = lat.size();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> rows(n, std::vector<double>(ncoef));
  std::vector<const double *> coef;
  for (auto &r : rows) {
    for (auto &v : r) v = u(rng);
    coef.push_back(r.data());
  }
  std::vector<Point<2>> x = lat.X;
  for (auto &p : x)
    for (int a = 0; a < 2; ++a) p[a] += 0.02 * l0 * u(rng);
  std::vector<const double *> xrows;
  const auto pos = cache.positions(x, xrows);

  std::vector<Point<2>> f(n, Point<2>{});
  auto frows = force_rows(f);
  std::size_t pairs = 0;
  pass(
      cache.view(), pos, coef, frows, [](int) { return false; }, pairs);
  double sum[2] = {0.0, 0.0}, scale = 0.0;
  for (const auto &p : f)
    for (int a = 0; a < 2; ++a) {
      sum[a] += p[a];
      scale = std::max(scale, std::fabs(p[a]));
    }
  ASSERT_GT(scale, 0.0);
  for (int a = 0; a < 2; ++a) EXPECT_LT(std::fabs(sum[a]), 1e-12 * scale * n);
  EXPECT_EQ(pairs, cache.j.size());

  std::vector<Point<2>> g(n, Point<2>{});
  g[7] = {{5.0, -5.0}};
  auto grows = force_rows(g);
  std::size_t unused = 0;
  pass(
      cache.view(), pos, coef, grows, [](int i) { return i == 7; }, unused);
  EXPECT_EQ(g[7][0], 5.0);
  EXPECT_EQ(g[7][1], -5.0);
  EXPECT_EQ(g[8][0], f[8][0]);
}

TEST(FamilyLoops, TensorForcesConserveMomentum)
{
  check_force_pass(5, [](const auto &view, const auto &pos, const auto &coef, auto &f, auto &&skip,
                         std::size_t &pairs) {
    mps::tensor_forces<2, true>(static_cast<int>(f.size()), view, pos, coef.data(), f.data(), skip,
                                [&](int, const double *, const double *) { pairs++; });
  });
}

TEST(FamilyLoops, PairwiseForcesConserveMomentum)
{
  check_force_pass(2, [](const auto &view, const auto &pos, const auto &coef, auto &f, auto &&skip,
                         std::size_t &pairs) {
    const std::vector<double> theta(f.size(), 0.01);
    mps::pairwise_forces<2, true>(
        static_cast<int>(f.size()), view, pos, theta.data(), coef.data(),
        // the same extension seen from both ends of a bond
        [&](int i, int k) { return 1e-4 * ((i + view.j[view.begin(i) + k]) % 3); }, f.data(), skip,
        [&](int, const double *, const double *) { pairs++; });
  });
}

// A bond whose plastic extension equals its strain carries only the volumetric part.
TEST(FamilyLoops, PairwisePlasticExtensionRemovesTheDeviatoricTension)
{
  const auto lat = square_lattice(3, 3, l0);
  const auto fam = build_families(lat.X, 1.5 * l0);
  const Cache<2> cache(fam, lat.X);
  std::vector<Point<2>> x = lat.X;
  for (auto &p : x) p[0] *= 1.01; // 1 % stretch along x
  std::vector<const double *> xrows;
  const auto pos = cache.positions(x, xrows);
  const auto view = cache.view();
  const std::vector<double> theta(lat.size(), 0.0);
  const std::vector<double> row = {0.0, 1e6};
  std::vector<const double *> coef(lat.size(), row.data());
  std::vector<Point<2>> f(lat.size(), Point<2>{});
  auto frows = force_rows(f);
  mps::pairwise_forces<2, false>(
      static_cast<int>(lat.size()), view, pos, theta.data(), coef.data(),
      [&](int i, int k) {
        double r0, r, w, dx[2];
        return mps::bond_strain<2>(view, pos, i, view.begin(i) + k, r0, r, w, dx);
      },
      frows.data(), [](int) { return false; }, [](int, const double *, const double *) {});
  for (const auto &p : f) {
    EXPECT_NEAR(p[0], 0.0, 1e-9);
    EXPECT_NEAR(p[1], 0.0, 1e-9);
  }
}

TEST(PlasticState, NamedSlotsRoundTrip)
{
  double row[mps::plastic::size] = {};
  Mat<3> C = Mat<3>::identity();
  C.a[0][1] = C.a[1][0] = 0.1;
  C.a[1][2] = C.a[2][1] = -0.2;
  C.a[2][2] = 1.3;
  mps::plastic::store_cp_inv(C, row);
  const Mat<3> back = mps::plastic::load_cp_inv(row);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_EQ(back.a[a][b], C.a[a][b]);
  EXPECT_EQ(mps::plastic::alpha, 6);
  EXPECT_EQ(mps::plastic::instability, 9);
  EXPECT_EQ(mps::plastic::melt, 10);
  EXPECT_EQ(mps::plastic::peak_temperature, 11);
  EXPECT_EQ(mps::plastic::conducted_strain, 12);
  EXPECT_EQ(mps::plastic::size, 13);
  double bonds[3 * mps::bond::size] = {};
  mps::bond::slot(bonds, 2)[mps::bond::trial_extension] = 4.0;
  EXPECT_EQ(bonds[2 * mps::bond::size + 1], 4.0);
}

mps::MaterialLaw copper_law()
{
  mps::MaterialLaw law;
  law.data.density = 8960;
  law.data.youngs = 124e9;
  law.data.poisson = 0.34;
  law.data.specific_heat = 383;
  law.data.taylor_quinney = 0.9;
  law.elastic = mps::elastic_constants(124e9, 0.34, 8960, mps::Kinematics::three_d);
  law.hardening = mps::CurveHardening({{0.0005, 62e6}, {0.2, 200e6}}, 124e9);
  return law;
}

TEST(MaterialLaw, ElasticStepKeepsThePlasticState)
{
  const auto law = copper_law();
  double state[mps::plastic::size] = {1, 1, 1, 0, 0, 0, 0.01, 300.0, 2.0},
         trial[mps::plastic::size] = {};
  Mat<3> F = Mat<3>::identity();
  F.a[0][0] = 1.0001;
  ASSERT_TRUE(mps::material_point<true>(law, F, state, trial, 1e-9, 1e-9).ok);
  EXPECT_EQ(trial[mps::plastic::alpha], state[mps::plastic::alpha]);
  EXPECT_EQ(trial[mps::plastic::temperature], 300.0);
  EXPECT_EQ(trial[mps::plastic::work], 2.0);
}

TEST(MaterialLaw, PlasticWorkHeatsByTheTaylorQuinneyFraction)
{
  const auto law = copper_law();
  const double V = 1e-9;
  double state[mps::plastic::size] = {1, 1, 1, 0, 0, 0, 0.0, 300.0, 0.0},
         trial[mps::plastic::size] = {};
  Mat<3> F = Mat<3>::identity();
  F.a[0][1] = 0.01; // shear well past yield
  ASSERT_TRUE(mps::material_point<true>(law, F, state, trial, 1e-9, V).ok);
  const double dalpha = trial[mps::plastic::alpha];
  ASSERT_GT(dalpha, 0.0);
  const double work = trial[mps::plastic::work] / V; // per volume, sigma_y dalpha
  const double dT = trial[mps::plastic::temperature] - 300.0;
  EXPECT_NEAR(dT, 0.9 * work / (8960 * 383), 1e-12 * dT);
  EXPECT_GT(work / dalpha, 62e6); // the flow stress at the end of the step
  EXPECT_LT(work / dalpha, 200e6);
  // a tabulated (isothermal) curve never raises the instability flag
  EXPECT_EQ(trial[mps::plastic::instability], 0.0);
}

// The particle update raises the flag at an unstable state and keeps it through later stable
// steps (a bond that formed stays formed).
// copper_law() with OFHC copper's Johnson-Cook hardening (Johnson & Cook 1983)
mps::MaterialLaw copper_jc_law()
{
  auto law = copper_law();
  mps::JohnsonCookHardening jc;
  jc.p = {90e6, 292e6, 0.31, 0.025, 1.09, 1.0};
  jc.T_ref = 298.0;
  jc.T_melt = 1356.0;
  law.hardening = jc;
  return law;
}

TEST(MaterialLaw, InstabilityFlagIsRaisedAndKept)
{
  const auto law = copper_jc_law();
  double state[mps::plastic::size] = {1, 1, 1, 0, 0, 0, 3.0, 700.0, 0.0, 0.0};
  state[mps::plastic::conducted_strain] = 3.0;
  double trial[mps::plastic::size] = {};
  law.heat(state, trial, 300e6, 1e-3, 1e-11, 1e-9); // rate 1e8 at alpha 3, 700 K: unstable
  EXPECT_EQ(trial[mps::plastic::instability], 1.0);
  state[mps::plastic::alpha] = state[mps::plastic::conducted_strain] = 0.05;
  state[mps::plastic::temperature] = 300.0;
  law.heat(state, trial, 300e6, 1e-3, 1e-11, 1e-9); // hardening dominates: stable
  EXPECT_EQ(trial[mps::plastic::instability], 0.0);
  state[mps::plastic::instability] = 1.0;
  law.heat(state, trial, 300e6, 0.0, 1e-11, 1e-9); // elastic step after the onset
  EXPECT_EQ(trial[mps::plastic::instability], 1.0);
}

// The flag reads the conducted strain, which grows with each increment: a particle whose own
// strain is past the instability but whose conducted strain (spread over its neighbours by fix
// mps/heat strain yes) is not, is stable; without conduction the two are the same.
TEST(MaterialLaw, InstabilityReadsTheConductedStrain)
{
  const auto law = copper_jc_law();
  double state[mps::plastic::size] = {1, 1, 1, 0, 0, 0, 3.0, 700.0, 0.0, 0.0};
  state[mps::plastic::conducted_strain] = 0.05;
  double trial[mps::plastic::size] = {};
  law.heat(state, trial, 300e6, 1e-3, 1e-11, 1e-9);
  EXPECT_EQ(trial[mps::plastic::conducted_strain], 0.05 + 1e-3);
  EXPECT_EQ(trial[mps::plastic::instability], 0.0);
  state[mps::plastic::conducted_strain] = 3.0;
  law.heat(state, trial, 300e6, 1e-3, 1e-11, 1e-9);
  EXPECT_EQ(trial[mps::plastic::conducted_strain], 3.0 + 1e-3);
  EXPECT_EQ(trial[mps::plastic::instability], 1.0);
}

} // namespace
