// The closed-form eigen-decomposition of symmetric 3x3 matrices against its definition and
// against an independent reference (cyclic Jacobi rotations to convergence, here in the test),
// on the matrices the J2 return meets: b_e = F C_p^-1 F^T near I (elastic strains 1e-8..1e-2),
// large strains, and exactly or nearly repeated eigenvalues (uniaxial and isotropic states).

#include "kernel/math/symmetric_eigen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using mps::Mat;

namespace {

// Reference: cyclic Jacobi to machine precision.
void jacobi(const Mat<3> &A, double lambda[3], Mat<3> &V)
{
  Mat<3> a = A;
  V = Mat<3>::identity();
  for (int sweep = 0; sweep < 100; ++sweep) {
    const double off = std::fabs(a.a[0][1]) + std::fabs(a.a[0][2]) + std::fabs(a.a[1][2]);
    if (off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a.a[p][q];
        if (apq == 0.0) continue;
        const double theta = 0.5 * (a.a[q][q] - a.a[p][p]) / apq;
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a.a[k][p], akq = a.a[k][q];
          a.a[k][p] = c * akp - s * akq;
          a.a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a.a[p][k], aqk = a.a[q][k];
          a.a[p][k] = c * apk - s * aqk;
          a.a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = V.a[k][p], vkq = V.a[k][q];
          V.a[k][p] = c * vkp - s * vkq;
          V.a[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int k = 0; k < 3; ++k) lambda[k] = a.a[k][k];
}

double norm(const Mat<3> &A)
{
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += A.a[i][j] * A.a[i][j];
  return std::sqrt(s);
}

Mat<3> deviator(const Mat<3> &A)
{
  Mat<3> D = A;
  const double m = (A.a[0][0] + A.a[1][1] + A.a[2][2]) / 3.0;
  for (int i = 0; i < 3; ++i) D.a[i][i] -= m;
  return D;
}

// log of a symmetric positive definite matrix from a decomposition
Mat<3> log_of(const Mat<3> &V, const double lambda[3])
{
  const double l[3] = {std::log(lambda[0]), std::log(lambda[1]), std::log(lambda[2])};
  return mps::spectral_compose(V, l);
}

Mat<3> rotation(std::mt19937 &g)
{
  std::normal_distribution<double> n(0.0, 1.0);
  double q[4], s = 0.0;
  for (double &x : q) {
    x = n(g);
    s += x * x;
  }
  s = 1.0 / std::sqrt(s);
  const double w = q[0] * s, x = q[1] * s, y = q[2] * s, z = q[3] * s;
  Mat<3> R;
  R.a[0][0] = 1 - 2 * (y * y + z * z), R.a[0][1] = 2 * (x * y - w * z),
  R.a[0][2] = 2 * (x * z + w * y);
  R.a[1][0] = 2 * (x * y + w * z), R.a[1][1] = 1 - 2 * (x * x + z * z),
  R.a[1][2] = 2 * (y * z - w * x);
  R.a[2][0] = 2 * (x * z - w * y), R.a[2][1] = 2 * (y * z + w * x),
  R.a[2][2] = 1 - 2 * (x * x + y * y);
  return R;
}

struct Errors {
  double orthonormal = 0, reconstruct = 0, deviator = 0, log_vs_reference = 0;
};

void check(const Mat<3> &A, Errors &e)
{
  double l[3], lr[3];
  Mat<3> V, Vr;
  mps::symmetric_eigen(A, l, V);
  jacobi(A, lr, Vr);
  const Mat<3> VtV = mps::transpose(V) * V;
  e.orthonormal = std::max(e.orthonormal, norm(VtV - Mat<3>::identity()));
  const Mat<3> B = mps::spectral_compose(V, l);
  e.reconstruct = std::max(e.reconstruct, norm(B - A) / norm(A));
  const double dn = norm(deviator(A));
  if (dn > 0.0) e.deviator = std::max(e.deviator, norm(deviator(B) - deviator(A)) / dn);
  const Mat<3> L = log_of(V, l), Lr = log_of(Vr, lr);
  const double ln = std::max(norm(deviator(Lr)), 1e-300);
  e.log_vs_reference = std::max(e.log_vs_reference, norm(deviator(L) - deviator(Lr)) / ln);
}

} // namespace

TEST(SymmetricEigen, ElasticLeftCauchyGreenTensors)
{
  std::mt19937 g(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // entries of F - I up to 0.3 (elastic b_e of metals stay within 1e-2 of I; trial states of a
  // shock go further). With larger random F, b_e gets near-singular and its smallest
  // eigenvalue, so its log, is known only to |A| eps absolutely by any method.
  for (double amp : {1e-8, 1e-5, 1e-2, 0.3}) {
    Errors e;
    for (int n = 0; n < 20000; ++n) {
      Mat<3> F = Mat<3>::identity();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) F.a[i][j] += amp * u(g);
      check(F * mps::transpose(F), e);
    }
    EXPECT_LT(e.orthonormal, 1e-14) << "amp " << amp;
    EXPECT_LT(e.reconstruct, 1e-14) << "amp " << amp;
    // the deviator (what the J2 return uses) to rounding of the full matrix: |A| eps / |dev A|
    EXPECT_LT(e.deviator, 1e-14 / std::min(1.0, amp)) << "amp " << amp;
    EXPECT_LT(e.log_vs_reference, 1e-13 / std::min(1.0, amp)) << "amp " << amp;
  }
}

TEST(SymmetricEigen, RepeatedAndNearlyRepeatedEigenvalues)
{
  // A = R D R^T with known D: the log against the exact R ln(D) R^T. Forming A rounds its
  // entries (~1) by eps, which is 2e-13 of its deviator (~1e-3): the floor of any method
  // (measured: closed form 2.4e-12, the Jacobi reference 1.6e-11 for the exactly repeated pair)
  std::mt19937 g(7);
  Errors e;
  double log_exact = 0.0;
  for (double gap : {0.0, 1e-15, 1e-12, 1e-8, 1e-4}) {
    for (int n = 0; n < 2000; ++n) {
      const Mat<3> R = rotation(g);
      // uniaxial-like (two equal) and the other order, around a near-I matrix
      for (double sign : {1.0, -1.0}) {
        const double d[3] = {1.0 + sign * 1e-3, 1.0 + gap, 1.0};
        Mat<3> D = Mat<3>::zero();
        for (int k = 0; k < 3; ++k) D.a[k][k] = d[k];
        const Mat<3> A = R * D * mps::transpose(R);
        check(A, e);
        double l[3];
        Mat<3> V;
        mps::symmetric_eigen(A, l, V);
        const double ld[3] = {std::log(d[0]), std::log(d[1]), std::log(d[2])};
        const Mat<3> Lx = mps::spectral_compose(R, ld);
        log_exact =
            std::max(log_exact, norm(deviator(log_of(V, l)) - deviator(Lx)) / norm(deviator(Lx)));
      }
    }
  }
  EXPECT_LT(e.orthonormal, 1e-14);
  EXPECT_LT(e.reconstruct, 1e-14);
  EXPECT_LT(e.deviator, 1e-11); // |dev| ~ 1e-3 against |A| ~ 1.7
  EXPECT_LT(log_exact, 1e-11);
}

TEST(SymmetricEigen, MultipleOfIdentity)
{
  Mat<3> A = 2.5 * Mat<3>::identity();
  double l[3];
  Mat<3> V;
  mps::symmetric_eigen(A, l, V);
  for (double x : l) EXPECT_EQ(x, 2.5);
  EXPECT_EQ(norm(V - Mat<3>::identity()), 0.0);
}
