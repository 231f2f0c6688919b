// The tensor (corrected MPS) formulation, total Lagrangian:
//   K_i = sum_j w_ij X_ij (x) X_ij          (reference shape tensor),  A_i = K_i^-1,
//   F_i = (sum_j w_ij x_ij (x) X_ij) A_i      (least-squares deformation gradient),
//   E   = sum_i V_i W(F_i) + sum_i k_i/2 sum_j w_ij |x_ij - F_i X_ij|^2.
// F_i minimises the second sum, so its derivative through F_i vanishes and both terms give a
// pair force that is the exact gradient of E:
//   f_i += w_ij [ (B_i + B_j) X_ij + (k_i + k_j) x_ij ],   B_i = V_i P_i A_i - k_i F_i,
// equal and opposite on j. The second term penalises the non-affine (hourglass) part of the
// motion only; affine fields, and so the patch test, are untouched by it. The stiffness
// k_i = alpha mu V_i / sum_j w_ij |X_ij|^2 makes alpha the ratio of hourglass to shear stiffness.
#pragma once

#include "kernel/math/small_matrix.h"

namespace mps {

template <int D> inline void accumulate_outer(Mat<D> &M, double w, const double *a, const double *b)
{
  for (int i = 0; i < D; ++i) {
    const double wa = w * a[i];
    for (int j = 0; j < D; ++j) M.a[i][j] += wa * b[j];
  }
}

// Per-particle coefficients of the pair force.
template <int D> struct TensorParticle {
  Mat<D> B;
  double k;
};

template <int D>
inline TensorParticle<D> tensor_coefficients(const Mat<D> &F, const Mat<D> &P, const Mat<D> &A,
                                             double volume, double k_hourglass)
{
  TensorParticle<D> c;
  c.B = volume * (P * A) - k_hourglass * F;
  c.k = k_hourglass;
  return c;
}

// Hourglass energy of one particle from the pair sum S = sum_j w_ij |x_ij|^2:
// sum_j w |x - F X|^2 = S - tr(F K F^T) because F is the least-squares fit.
template <int D>
inline double hourglass_energy(const Mat<D> &F, const Mat<D> &K, double S, double k_hourglass)
{
  const double fit = trace(F * K * transpose(F));
  const double r = S - fit;
  return 0.5 * k_hourglass * (r > 0.0 ? r : 0.0);
}

// Axisymmetry: the radial force of a ring of initial volume V0 at radius r from its hoop
// Kirchhoff stress tau_tt, -dE/dr of V0 W through the hoop stretch r / R: -V0 tau_tt / r, the
// same on any reference (the increment's P_tt / R_ref is tau_tt / r).
inline double hoop_force(double volume, double tau_tt, double r)
{
  return -volume * tau_tt / r;
}

// Pair force on i (minus on j) from the coefficients of both ends.
template <int D>
inline void tensor_pair_force(const TensorParticle<D> &ci, const TensorParticle<D> &cj, double w,
                              const double *X, const double *x, double *f)
{
  const double kk = ci.k + cj.k;
  for (int a = 0; a < D; ++a) {
    double s = kk * x[a];
    for (int b = 0; b < D; ++b) s += (ci.B.a[a][b] + cj.B.a[a][b]) * X[b];
    f[a] = w * s;
  }
}

} // namespace mps
