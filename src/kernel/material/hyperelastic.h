// Compressible neo-Hookean law in Simo's decoupled form, used by the tensor formulation:
//   W = K/2 (J^2/2 - 1/2 - ln J) + mu/2 (tr bbar - n),   bbar = J^(-2/n) F F^T,
//   tau = K/2 (J^2 - 1) I + mu dev(bbar)                   (Kirchhoff stress),
// with n the law's dimension (3 for plane strain and 3D, 2 for the plane-stress law). It is
// frame-indifferent, linearises to lambda tr(eps) I + 2 mu eps, and stays stable under strong
// compression (W -> infinity as J -> 0), unlike St. Venant-Kirchhoff.
#pragma once

#include "kernel/math/small_matrix.h"

#include <cmath>

namespace mps {

// Returns false when J <= 0 (an inverted particle); tau and W are then left untouched.
template <int N>
inline bool neo_hookean(const Mat<N> &F, double bulk, double mu, Mat<N> &tau, double &W)
{
  const double J = determinant(F);
  if (!(J > 0.0)) return false;
  const Mat<N> b = F * transpose(F);
  const double scale = std::pow(J, -2.0 / N);
  const double trbbar = scale * trace(b);
  const double p = 0.5 * bulk * (J * J - 1.0);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) tau.a[i][j] = mu * scale * b.a[i][j];
  for (int i = 0; i < N; ++i) tau.a[i][i] += p - mu * trbbar / N;
  W = 0.5 * bulk * (0.5 * (J * J - 1.0) - std::log(J)) + 0.5 * mu * (trbbar - N);
  return true;
}

// First Piola-Kirchhoff stress P = tau F^-T.
template <int N> inline bool first_piola(const Mat<N> &F, const Mat<N> &tau, Mat<N> &P)
{
  Mat<N> Finv;
  if (!invert(F, Finv)) return false;
  P = tau * transpose(Finv);
  return true;
}

} // namespace mps
