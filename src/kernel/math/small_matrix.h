// Fixed-size D x D matrices and D-vectors for the particle kernels (D = 2 or 3).
#pragma once

#include <cmath>

namespace mps {

template <int D> struct Vec {
  double v[D];
  double &operator[](int i) { return v[i]; }
  double operator[](int i) const { return v[i]; }
};

template <int D> struct Mat {
  double a[D][D];
  double *operator[](int i) { return a[i]; }
  const double *operator[](int i) const { return a[i]; }

  static Mat zero()
  {
    Mat m{};
    return m;
  }
  static Mat identity()
  {
    Mat m{};
    for (int i = 0; i < D; ++i) m.a[i][i] = 1.0;
    return m;
  }
};

template <int D> inline Mat<D> operator*(const Mat<D> &A, const Mat<D> &B)
{
  Mat<D> C{};
  for (int i = 0; i < D; ++i)
    for (int k = 0; k < D; ++k)
      for (int j = 0; j < D; ++j) C.a[i][j] += A.a[i][k] * B.a[k][j];
  return C;
}

template <int D> inline Vec<D> operator*(const Mat<D> &A, const Vec<D> &x)
{
  Vec<D> y{};
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) y.v[i] += A.a[i][j] * x.v[j];
  return y;
}

template <int D> inline Mat<D> operator+(const Mat<D> &A, const Mat<D> &B)
{
  Mat<D> C;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) C.a[i][j] = A.a[i][j] + B.a[i][j];
  return C;
}

template <int D> inline Mat<D> operator-(const Mat<D> &A, const Mat<D> &B)
{
  Mat<D> C;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) C.a[i][j] = A.a[i][j] - B.a[i][j];
  return C;
}

template <int D> inline Mat<D> operator*(double s, const Mat<D> &A)
{
  Mat<D> C;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) C.a[i][j] = s * A.a[i][j];
  return C;
}

template <int D> inline Mat<D> transpose(const Mat<D> &A)
{
  Mat<D> T;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) T.a[i][j] = A.a[j][i];
  return T;
}

template <int D> inline double trace(const Mat<D> &A)
{
  double t = 0.0;
  for (int i = 0; i < D; ++i) t += A.a[i][i];
  return t;
}

template <int D> inline double contract(const Mat<D> &A, const Mat<D> &B)
{
  double s = 0.0;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) s += A.a[i][j] * B.a[i][j];
  return s;
}

inline double determinant(const Mat<2> &A)
{
  return A.a[0][0] * A.a[1][1] - A.a[0][1] * A.a[1][0];
}

inline double determinant(const Mat<3> &A)
{
  return A.a[0][0] * (A.a[1][1] * A.a[2][2] - A.a[1][2] * A.a[2][1]) -
         A.a[0][1] * (A.a[1][0] * A.a[2][2] - A.a[1][2] * A.a[2][0]) +
         A.a[0][2] * (A.a[1][0] * A.a[2][1] - A.a[1][1] * A.a[2][0]);
}

// Inverse by the adjugate; returns false (and leaves inv untouched) when |det| <= tiny * scale,
// where scale is the product of the row norms, so the test is independent of units.
inline bool invert(const Mat<2> &A, Mat<2> &inv, double tiny = 1e-12)
{
  const double det = determinant(A);
  const double scale = std::sqrt((A.a[0][0] * A.a[0][0] + A.a[0][1] * A.a[0][1]) *
                                 (A.a[1][0] * A.a[1][0] + A.a[1][1] * A.a[1][1]));
  if (!(std::fabs(det) > tiny * scale)) return false;
  const double r = 1.0 / det;
  inv.a[0][0] = A.a[1][1] * r;
  inv.a[0][1] = -A.a[0][1] * r;
  inv.a[1][0] = -A.a[1][0] * r;
  inv.a[1][1] = A.a[0][0] * r;
  return true;
}

inline bool invert(const Mat<3> &A, Mat<3> &inv, double tiny = 1e-12)
{
  const double det = determinant(A);
  double scale = 1.0;
  for (int i = 0; i < 3; ++i)
    scale *= std::sqrt(A.a[i][0] * A.a[i][0] + A.a[i][1] * A.a[i][1] + A.a[i][2] * A.a[i][2]);
  if (!(std::fabs(det) > tiny * scale)) return false;
  const double r = 1.0 / det;
  inv.a[0][0] = (A.a[1][1] * A.a[2][2] - A.a[1][2] * A.a[2][1]) * r;
  inv.a[0][1] = (A.a[0][2] * A.a[2][1] - A.a[0][1] * A.a[2][2]) * r;
  inv.a[0][2] = (A.a[0][1] * A.a[1][2] - A.a[0][2] * A.a[1][1]) * r;
  inv.a[1][0] = (A.a[1][2] * A.a[2][0] - A.a[1][0] * A.a[2][2]) * r;
  inv.a[1][1] = (A.a[0][0] * A.a[2][2] - A.a[0][2] * A.a[2][0]) * r;
  inv.a[1][2] = (A.a[0][2] * A.a[1][0] - A.a[0][0] * A.a[1][2]) * r;
  inv.a[2][0] = (A.a[1][0] * A.a[2][1] - A.a[1][1] * A.a[2][0]) * r;
  inv.a[2][1] = (A.a[0][1] * A.a[2][0] - A.a[0][0] * A.a[2][1]) * r;
  inv.a[2][2] = (A.a[0][0] * A.a[1][1] - A.a[0][1] * A.a[1][0]) * r;
  return true;
}

// In-plane block of a 3x3 matrix, and the 3x3 embedding of a 2x2 one with a given zz entry.
inline Mat<2> in_plane(const Mat<3> &A)
{
  Mat<2> B;
  B.a[0][0] = A.a[0][0];
  B.a[0][1] = A.a[0][1];
  B.a[1][0] = A.a[1][0];
  B.a[1][1] = A.a[1][1];
  return B;
}

inline Mat<3> embed(const Mat<2> &A, double zz)
{
  Mat<3> B{};
  B.a[0][0] = A.a[0][0];
  B.a[0][1] = A.a[0][1];
  B.a[1][0] = A.a[1][0];
  B.a[1][1] = A.a[1][1];
  B.a[2][2] = zz;
  return B;
}

} // namespace mps

namespace mps {

// Identities for D = 3 (and for 2D in-plane blocks), so dimension-generic code can call both.
inline Mat<3> embed(const Mat<3> &A, double)
{
  return A;
}
inline Mat<2> in_plane(const Mat<2> &A)
{
  return A;
}

} // namespace mps
