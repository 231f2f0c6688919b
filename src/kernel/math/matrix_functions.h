// Logarithm and exponential of symmetric 3x3 matrices near the identity, by series, for the J2
// return of metals: their elastic left Cauchy-Green tensor b_e stays within a few per mille of
// the identity (elastic strains are below the yield strain), where a few products of symmetric
// matrices are cheaper, and more accurate, than an eigen-decomposition with its trigonometric
// and logarithmic calls. Both functions return false outside the range where the truncated
// series is accurate to round-off, and the caller then takes the spectral route. The series
// are truncated where the next term falls below 1e-17, so the usual b_e needs three terms.
#pragma once

#include "kernel/math/small_matrix.h"

#include <cmath>

namespace mps {

// A symmetric 3x3 matrix: xx, yy, zz, xy, xz, yz.
struct Sym {
  double s[6];
};

inline Sym sym_of(const Mat<3> &A)
{
  return {{A.a[0][0], A.a[1][1], A.a[2][2], A.a[0][1], A.a[0][2], A.a[1][2]}};
}

inline Mat<3> mat_of(const Sym &A)
{
  Mat<3> M;
  M.a[0][0] = A.s[0];
  M.a[1][1] = A.s[1];
  M.a[2][2] = A.s[2];
  M.a[0][1] = M.a[1][0] = A.s[3];
  M.a[0][2] = M.a[2][0] = A.s[4];
  M.a[1][2] = M.a[2][1] = A.s[5];
  return M;
}

inline double sym_norm2(const Sym &A)
{
  return A.s[0] * A.s[0] + A.s[1] * A.s[1] + A.s[2] * A.s[2] +
         2.0 * (A.s[3] * A.s[3] + A.s[4] * A.s[4] + A.s[5] * A.s[5]);
}

// A B for symmetric A and B that commute (powers and functions of one matrix), so that the
// product is symmetric: six entries.
inline Sym sym_mul(const Sym &A, const Sym &B)
{
  const double *a = A.s, *b = B.s;
  return {{a[0] * b[0] + a[3] * b[3] + a[4] * b[4], a[3] * b[3] + a[1] * b[1] + a[5] * b[5],
           a[4] * b[4] + a[5] * b[5] + a[2] * b[2], a[0] * b[3] + a[3] * b[1] + a[4] * b[5],
           a[0] * b[4] + a[3] * b[5] + a[4] * b[2], a[3] * b[4] + a[1] * b[5] + a[5] * b[2]}};
}

// c I + A B (A, B commuting)
inline Sym sym_shift_mul(double c, const Sym &A, const Sym &B)
{
  Sym C = sym_mul(A, B);
  C.s[0] += c;
  C.s[1] += c;
  C.s[2] += c;
  return C;
}

// ||b - I||_F bound of the logarithm's series: the eigenvalues of b lie in [0.9, 1.1].
constexpr double SERIES_RADIUS = 0.1;

// ln b for symmetric positive definite b with ||b - I||_F <= SERIES_RADIUS:
//   ln b = 2 atanh(Y) = 2 (Y + Y^3/3 + Y^5/5 + ...),   Y = (b - I)(b + I)^-1,
// Y symmetric (b - I and (b + I)^-1 commute), ||Y|| <= 0.1/1.9.
inline bool log_near_identity(const Sym &b, Sym &L)
{
  Sym X = b;
  X.s[0] -= 1.0;
  X.s[1] -= 1.0;
  X.s[2] -= 1.0;
  const double x2 = sym_norm2(X);
  if (!(x2 <= SERIES_RADIUS * SERIES_RADIUS)) return false;
  // (b + I)^-1 by the adjugate; det(b + I) >= 1.9^3
  const double p = b.s[0] + 1.0, q = b.s[1] + 1.0, r = b.s[2] + 1.0;
  const double u = b.s[3], v = b.s[4], w = b.s[5];
  const double c0 = q * r - w * w, c1 = p * r - v * v, c2 = p * q - u * u;
  const double c3 = v * w - u * r, c4 = u * w - v * q, c5 = u * v - p * w;
  const double det = p * c0 + u * c3 + v * c4;
  const Sym inv = {{c0 / det, c1 / det, c2 / det, c3 / det, c4 / det, c5 / det}};
  const Sym Y = sym_mul(X, inv), Y2 = sym_mul(Y, Y);
  // terms Y^(2k+1)/(2k+1) for k = 0..n-1, with ||Y||^(2n+1) below 1e-17
  const double y2 = sym_norm2(Y);
  int n = 1;
  for (double t = y2 * std::sqrt(y2); n < 8 && t > 1e-17; t *= y2) n++;
  // Horner in Y^2: 1 + Y^2/3 + Y^4/5 + ...
  Sym S = {{1.0 / (2 * n - 1), 1.0 / (2 * n - 1), 1.0 / (2 * n - 1), 0.0, 0.0, 0.0}};
  for (int k = n - 2; k >= 0; --k) S = sym_shift_mul(1.0 / (2 * k + 1), Y2, S);
  L = sym_mul(Y, S);
  for (double &e : L.s) e *= 2.0;
  return true;
}

// exp M for symmetric M with ||M||_F <= 2 SERIES_RADIUS, by its Taylor series, truncated where
// the next term falls below 1e-17 (at most M^12/12!).
inline bool exp_near_zero(const Sym &M, Sym &E)
{
  const double m = std::sqrt(sym_norm2(M));
  if (!(m <= 2.0 * SERIES_RADIUS)) return false;
  int n = 0;
  double t = m; // bound of the first omitted term, M^(n+1)/(n+1)!
  while (n < 12 && t > 1e-17) {
    n++;
    t *= m / (n + 1);
  }
  // Horner: I + M (I + M/2 (I + M/3 (... (I + M/n))))
  E = {{1.0, 1.0, 1.0, 0.0, 0.0, 0.0}};
  for (int k = n; k >= 1; --k) {
    E = sym_mul(M, E);
    for (double &e : E.s) e *= 1.0 / k;
    E.s[0] += 1.0;
    E.s[1] += 1.0;
    E.s[2] += 1.0;
  }
  return true;
}

} // namespace mps
