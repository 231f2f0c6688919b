// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: robust for
// repeated eigenvalues and accurate to rounding, which the log-strain plasticity needs.
#pragma once

#include "small_matrix.h"

#include <cmath>

namespace mps {

// A = V diag(lambda) V^T; the columns of V are the eigenvectors.
inline void symmetric_eigen(const Mat<3> &A, double lambda[3], Mat<3> &V)
{
  Mat<3> a = A;
  V = Mat<3>::identity();
  const double scale = std::fabs(a.a[0][0]) + std::fabs(a.a[1][1]) + std::fabs(a.a[2][2]) +
                       std::fabs(a.a[0][1]) + std::fabs(a.a[0][2]) + std::fabs(a.a[1][2]);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = std::fabs(a.a[0][1]) + std::fabs(a.a[0][2]) + std::fabs(a.a[1][2]);
    if (off <= 1e-18 * scale) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a.a[p][q];
        if (std::fabs(apq) <= 1e-300) continue;
        const double theta = 0.5 * (a.a[q][q] - a.a[p][p]) / apq;
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) { // A <- A J (columns p, q)
          const double akp = a.a[k][p], akq = a.a[k][q];
          a.a[k][p] = c * akp - s * akq;
          a.a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) { // A <- J^T A (rows p, q)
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

// V diag(d) V^T
inline Mat<3> spectral_compose(const Mat<3> &V, const double d[3])
{
  Mat<3> M{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) M.a[i][j] += V.a[i][k] * d[k] * V.a[j][k];
  return M;
}

} // namespace mps
