// Eigen-decomposition of a symmetric 3x3 matrix in closed form, for the log strains of the J2
// return (every particle, every step). Eigenvalues from the trigonometric solution of the
// characteristic cubic of the deviator; eigenvectors as in Eberly's robust solver ("A robust
// eigensolver for 3x3 symmetric matrices", Geometric Tools, 2014): first that of the eigenvalue
// farthest from the other two, from the largest cross product of two rows of A - lambda I; the
// other two from the 2x2 problem in the plane orthogonal to it. Repeated eigenvalues need no
// special case: any basis of their plane is returned, V stays orthonormal to rounding, and
// isotropic functions V f(lambda) V^T are accurate.
#pragma once

#include "kernel/math/small_matrix.h"

#include <cmath>

namespace mps {

namespace detail {

inline void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

inline double dot3(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Unit eigenvector of the symmetric A for the simple eigenvalue lambda.
inline void simple_eigenvector(const Mat<3> &A, double lambda, double *v)
{
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = A.a[i][j] - (i == j ? lambda : 0.0);
  double c[3][3];
  cross3(r[0], r[1], c[0]);
  cross3(r[0], r[2], c[1]);
  cross3(r[1], r[2], c[2]);
  int best = 0;
  double n2 = dot3(c[0], c[0]);
  for (int k = 1; k < 3; ++k) {
    const double m = dot3(c[k], c[k]);
    if (m > n2) {
      n2 = m;
      best = k;
    }
  }
  if (n2 > 0.0) {
    const double s = 1.0 / std::sqrt(n2);
    for (int k = 0; k < 3; ++k) v[k] = c[best][k] * s;
  } else { // A = lambda I: any direction
    v[0] = 1.0;
    v[1] = v[2] = 0.0;
  }
}

// Two unit vectors completing the unit v to an orthonormal basis.
inline void complete_basis(const double *v, double *u, double *w)
{
  if (std::fabs(v[0]) > std::fabs(v[1])) {
    const double s = 1.0 / std::sqrt(v[0] * v[0] + v[2] * v[2]);
    u[0] = -v[2] * s;
    u[1] = 0.0;
    u[2] = v[0] * s;
  } else {
    const double s = 1.0 / std::sqrt(v[1] * v[1] + v[2] * v[2]);
    u[0] = 0.0;
    u[1] = v[2] * s;
    u[2] = -v[1] * s;
  }
  cross3(v, u, w);
}

} // namespace detail

// A = V diag(lambda) V^T; the columns of V are the eigenvectors, lambda in descending order.
inline void symmetric_eigen(const Mat<3> &A, double lambda[3], Mat<3> &V)
{
  const double m = (A.a[0][0] + A.a[1][1] + A.a[2][2]) / 3.0;
  const double b00 = A.a[0][0] - m, b11 = A.a[1][1] - m, b22 = A.a[2][2] - m;
  const double b01 = A.a[0][1], b02 = A.a[0][2], b12 = A.a[1][2];
  const double off = b01 * b01 + b02 * b02 + b12 * b12;
  const double p2 = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) / 6.0;
  if (!(p2 > 0.0)) { // a multiple of I
    lambda[0] = lambda[1] = lambda[2] = m;
    V = Mat<3>::identity();
    return;
  }
  const double p = std::sqrt(p2);
  // det(B / p) / 2 = cos(3 phi), B the deviator
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  double r = 0.5 * det / (p2 * p);
  r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
  const double phi = std::acos(r) / 3.0;
  // the eigenvalue farthest from the other two (the largest if r >= 0, else the smallest) is
  // well conditioned even where the cubic's other two roots are not: take only it from there
  const double two_pi_3 = 2.0943951023931954923;
  const double far = m + 2.0 * p * (r >= 0.0 ? std::cos(phi) : std::cos(phi + two_pi_3));
  double v0[3], u[3], w[3];
  detail::simple_eigenvector(A, far, v0);
  detail::complete_basis(v0, u, w);
  // the other two from A restricted to the plane span{u, w}: a symmetric 2x2, solved by one
  // Jacobi rotation (accurate however close the two are)
  double Av0[3], Au[3], Aw[3];
  for (int i = 0; i < 3; ++i) {
    Av0[i] = A.a[i][0] * v0[0] + A.a[i][1] * v0[1] + A.a[i][2] * v0[2];
    Au[i] = A.a[i][0] * u[0] + A.a[i][1] * u[1] + A.a[i][2] * u[2];
    Aw[i] = A.a[i][0] * w[0] + A.a[i][1] * w[1] + A.a[i][2] * w[2];
  }
  const double s00 = detail::dot3(u, Au), s01 = detail::dot3(u, Aw), s11 = detail::dot3(w, Aw);
  const double half = 0.5 * (s00 - s11), rad = std::sqrt(half * half + s01 * s01);
  const double theta = 0.5 * std::atan2(s01, half);
  const double c = std::cos(theta), sn = std::sin(theta);
  double v1[3], v2[3];
  for (int k = 0; k < 3; ++k) {
    v1[k] = c * u[k] + sn * w[k]; // eigenvalue mean + rad
    v2[k] = -sn * u[k] + c * w[k];
  }
  const double mean = 0.5 * (s00 + s11);
  const double l0 = detail::dot3(v0, Av0), l1 = mean + rad, l2 = mean - rad;
  // descending order
  const double *col[3];
  if (r >= 0.0) {
    lambda[0] = l0, lambda[1] = l1, lambda[2] = l2;
    col[0] = v0, col[1] = v1, col[2] = v2;
  } else {
    lambda[0] = l1, lambda[1] = l2, lambda[2] = l0;
    col[0] = v1, col[1] = v2, col[2] = v0;
  }
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) V.a[k][j] = col[j][k];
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
