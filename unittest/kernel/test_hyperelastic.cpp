// Compressible neo-Hookean law (Simo's decoupled form) for the 2D (plane-stress) and 3D laws:
// the reference state, objectivity, linearisation to Hooke's law, P = dW/dF, and inverted F.
#include "lattice.h"

#include "kernel/material/elastic.h"
#include "kernel/material/hyperelastic.h"

#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

using namespace mps_test;

namespace {

// Copper. The N = 2 law is the plane-stress one; N = 3 serves plane strain and 3D.
template <int N> mps::ElasticConstants copper()
{
  return mps::elastic_constants(124e9, 0.34, 8960,
                                N == 2 ? mps::Kinematics::plane_stress : mps::Kinematics::three_d);
}

template <int N> struct Stress {
  Mat<N> tau{};
  double W = 0.0;
  bool ok = false;
};

template <int N> Stress<N> evaluate(const Mat<N> &F)
{
  const auto c = copper<N>();
  Stress<N> s;
  s.ok = mps::neo_hookean(F, c.bulk, c.mu, s.tau, s.W);
  return s;
}

// Random F = I + scale * R with det F >= 0.2.
template <int N> Mat<N> random_deformation(std::mt19937 &rng, double scale)
{
  for (;;) {
    const Mat<N> F = Mat<N>::identity() + random_matrix<N>(rng, scale);
    if (mps::determinant(F) >= 0.2) return F;
  }
}

template <class T> class NeoHookean : public ::testing::Test {
 protected:
  static constexpr int N = T::value;
};

using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;

struct DimensionName {
  template <class T> static std::string GetName(int) { return "N" + std::to_string(T::value); }
};

TYPED_TEST_SUITE(NeoHookean, Dimensions, DimensionName);

} // namespace

TYPED_TEST(NeoHookean, ZeroStressAndEnergyAtIdentity)
{
  constexpr int N = TestFixture::N;
  const auto s = evaluate<N>(Mat<N>::identity());
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.W, 0.0);
  EXPECT_EQ(max_abs(s.tau), 0.0);
}

TYPED_TEST(NeoHookean, EnergyIsPositiveAwayFromIdentity)
{
  constexpr int N = TestFixture::N;
  std::mt19937 rng(11);
  for (int k = 0; k < 50; ++k) {
    const auto s = evaluate<N>(random_deformation<N>(rng, 0.3));
    ASSERT_TRUE(s.ok);
    EXPECT_GT(s.W, 0.0);
  }
  // W grows without bound under compression (-K/2 ln J): J = 1e-10^N gives W > 10 K.
  double prev = 0.0;
  for (double scale : {0.9, 0.5, 0.1, 1e-3, 1e-10}) {
    const auto s = evaluate<N>(scale * Mat<N>::identity());
    ASSERT_TRUE(s.ok);
    EXPECT_GT(s.W, prev) << "scale " << scale;
    prev = s.W;
  }
  EXPECT_GT(prev, 10.0 * copper<N>().bulk);
}

TYPED_TEST(NeoHookean, RotationInvariance)
{
  constexpr int N = TestFixture::N;
  std::mt19937 rng(12);
  for (int k = 0; k < 20; ++k) {
    const Mat<N> F = random_deformation<N>(rng, 0.3);
    const Mat<N> Q = random_rotation<N>(rng);
    const auto s = evaluate<N>(F);
    const auto r = evaluate<N>(Q * F);
    ASSERT_TRUE(s.ok && r.ok);
    EXPECT_NEAR(r.W, s.W, 1e-12 * s.W);
    const Mat<N> expected = Q * s.tau * mps::transpose(Q);
    EXPECT_LE(max_abs(r.tau - expected), 1e-12 * max_abs(s.tau));
  }
}

TYPED_TEST(NeoHookean, QuarterTurnIsStressFree)
{
  constexpr int N = TestFixture::N;
  Mat<N> Q;
  if constexpr (N == 2)
    Q = rotation(0.5 * pi);
  else
    Q = rotation(Vec<3>{0.3, -0.5, 0.8}, 0.5 * pi);
  const auto s = evaluate<N>(Q);
  ASSERT_TRUE(s.ok);
  const auto c = copper<N>();
  EXPECT_LE(max_abs(s.tau), 1e-14 * c.bulk);
  EXPECT_LE(std::fabs(s.W), 1e-14 * c.bulk);
}

// tau(I + eps H) = lambda tr(e) I + 2 mu e + O(eps^2), e = eps sym(H), lambda = bulk - 2 mu / N.
TYPED_TEST(NeoHookean, LinearisesToHookesLaw)
{
  constexpr int N = TestFixture::N;
  const auto c = copper<N>();
  const double lambda = c.bulk - 2.0 * c.mu / N;
  EXPECT_NEAR(lambda, c.lambda, 1e-12 * c.lambda) << "lambda of elastic.h";
  std::mt19937 rng(13);
  for (int k = 0; k < 10; ++k) {
    const Mat<N> H = random_matrix<N>(rng);
    double err[2];
    for (int m = 0; m < 2; ++m) {
      const double eps = 1e-3 / (1 << m);
      const Mat<N> e = eps * sym(H);
      Mat<N> lin = 2.0 * c.mu * e;
      for (int a = 0; a < N; ++a) lin[a][a] += lambda * mps::trace(e);
      const auto s = evaluate<N>(Mat<N>::identity() + eps * H);
      ASSERT_TRUE(s.ok);
      err[m] = max_abs(s.tau - lin) / (c.bulk * eps);
      EXPECT_LE(err[m], 10.0 * eps) << "remainder is not O(eps^2)";
    }
    // halving eps divides the remainder by 4
    EXPECT_NEAR(err[0] / err[1], 2.0, 0.1) << "err(eps)/(eps) over err(eps/2)/(eps/2)";
  }
}

TYPED_TEST(NeoHookean, FirstPiolaIsEnergyDerivative)
{
  constexpr int N = TestFixture::N;
  std::mt19937 rng(14);
  for (int k = 0; k < 20; ++k) {
    const Mat<N> F = random_deformation<N>(rng, 0.4);
    const auto s = evaluate<N>(F);
    ASSERT_TRUE(s.ok);
    Mat<N> P;
    ASSERT_TRUE(mps::first_piola(F, s.tau, P));
    Mat<N> Pfd;
    const double h = 1e-6;
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b) {
        Mat<N> Fp = F, Fm = F;
        Fp[a][b] += h;
        Fm[a][b] -= h;
        const auto sp = evaluate<N>(Fp), sm = evaluate<N>(Fm);
        ASSERT_TRUE(sp.ok && sm.ok);
        Pfd[a][b] = (sp.W - sm.W) / (2 * h);
      }
    EXPECT_LE(max_abs(Pfd - P), 1e-6 * max_abs(P)) << "sample " << k;
  }
}

TYPED_TEST(NeoHookean, RejectsNonPositiveDeterminant)
{
  constexpr int N = TestFixture::N;
  const auto c = copper<N>();
  Mat<N> singular = Mat<N>::identity();
  singular[N - 1][N - 1] = 0.0;
  singular[0][N - 1] = 0.5;
  Mat<N> reflection = Mat<N>::identity();
  reflection[0][0] = -1.0;
  std::vector<Mat<N>> bad{singular, reflection, 0.9 * reflection};
  if constexpr (N % 2 == 1) bad.push_back(-1.0 * Mat<N>::identity()); // point inversion
  for (const Mat<N> &F : bad) {
    ASSERT_LE(mps::determinant(F), 0.0);
    Mat<N> tau = 7.0 * Mat<N>::identity();
    double W = 42.0;
    EXPECT_FALSE(mps::neo_hookean(F, c.bulk, c.mu, tau, W));
    EXPECT_EQ(W, 42.0) << "W must be left untouched";
    EXPECT_EQ(tau[0][0], 7.0) << "tau must be left untouched";
  }
  Mat<N> P;
  EXPECT_FALSE(mps::first_piola(singular, Mat<N>::identity(), P));
}
