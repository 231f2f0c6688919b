// Where the particle spacing changes inside a body (a multi-resolution body), the tensor
// formulation's gradient F_i = sum_j x_ij (x) g_ij, g_ij = w_ij A_i X_ij, stays exact on linear
// fields but is no longer consistent with the volumes: a uniform stress P leaves the force
// P r_i on the particles near the change, with the uniform-stress residual
//   r_i = sum_j w_ij (V_i A_i + V_j A_j) X_ij,
// which is zero in a uniform lattice away from its faces. The correction adds to each gradient
// weight a term along a per-particle vector b_i,
//   g_ij = w_ij [ A_i X_ij + (1 - X_ij . c_i) b_i ],   c_i = A_i m_i,  m_i = sum_j w_ij X_ij,
// that is F_i = F_i^LS + h_i (x) b_i with h_i = sum_j w_ij x_ij - F_i^LS m_i, the first moment of
// the non-affine part of the motion: it vanishes on linear fields, so F stays exact there. The
// weights are fixed in the reference, so E = sum_i V_i W(F_i) keeps an exact gradient
//   f_i += w_ij [ (1 - X_ij . c_i) beta_i - (1 + X_ij . c_j) beta_j ],   beta_i = V_i P_i b_i,
// and the vectors b solve, on the constrained particles (the band around the change, without the
// faces), the linear system r_i + (L b)_i = 0 with
//   (L b)_i = V_i sigma_i b_i - sum_j w_ij V_j (1 + X_ij . c_j) b_j,  sigma_i = sum_j w_ij (1 -
//   X_ij . c_i),
// b = 0 elsewhere (Jacobi sweeps). This is the integration constraint of variationally
// consistent meshfree integration (Chen et al., IJNME 95, 2013) in the particles' own terms.
// The hourglass penalty keeps the least-squares F^LS (its force is unchanged).
#pragma once

#include "kernel/math/small_matrix.h"

namespace mps {

// The reference moments of particle i's family that the correction needs.
template <int D> struct TransitionMoments {
  Vec<D> m;     // sum_j w X_ij
  Vec<D> c;     // A_i m
  double sigma; // sum_j w (1 - X_ij . c), >= 0 (the least-squares residual of the constant 1)
  double sum_w;
  double sum_wr; // sum_j w |X_ij| (the scale of |m|)
};

template <int D, class Fam, class Pos>
inline TransitionMoments<D> transition_moments(const Fam &fam, const Pos &pos, int i,
                                               const Mat<D> &A)
{
  TransitionMoments<D> t{};
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double X[D];
    pos.template reference<D>(i, fam.code(i, c), X);
    const double w = fam.w[c];
    double r2 = 0.0;
    for (int a = 0; a < D; a++) {
      t.m.v[a] += w * X[a];
      r2 += X[a] * X[a];
    }
    t.sum_w += w;
    t.sum_wr += w * std::sqrt(r2);
  }
  t.c = A * t.m;
  double mc = 0.0;
  for (int a = 0; a < D; a++) mc += t.m.v[a] * t.c.v[a];
  t.sigma = t.sum_w - mc;
  return t;
}

// r_i = sum_j w_ij (V_i A_i + V_j A_j) X_ij; shape(j) gives A_j (owned and ghost), volume[j] V_j
template <int D, class Fam, class Pos, class Shape>
inline Vec<D> uniform_stress_residual(const Fam &fam, const Pos &pos, int i, const double *volume,
                                      Shape &&shape)
{
  Vec<D> r{};
  const Mat<D> Ai = shape(i);
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    const int code = fam.code(i, c);
    const int j = pos.index(code);
    double X[D];
    pos.template reference<D>(i, code, X);
    const Mat<D> S = volume[i] * Ai + volume[j] * shape(j);
    const double w = fam.w[c];
    for (int a = 0; a < D; a++)
      for (int b = 0; b < D; b++) r.v[a] += w * S.a[a][b] * X[b];
  }
  return r;
}

// The off-diagonal part of (L b)_i: sum_j w_ij V_j (1 + X_ij . c_j) b_j (c and b rows of 3,
// owned and ghost)
template <int D, class Fam, class Pos>
inline Vec<D> transition_coupling(const Fam &fam, const Pos &pos, int i, const double *volume,
                                  const double *const *c, const double *const *b)
{
  Vec<D> s{};
  for (int k = fam.begin(i); k < fam.end(i); k++) {
    const int code = fam.code(i, k);
    const int j = pos.index(code);
    double X[D];
    pos.template reference<D>(i, code, X);
    double xc = 0.0;
    for (int a = 0; a < D; a++) xc += X[a] * c[j][a];
    const double q = fam.w[k] * volume[j] * (1.0 + xc);
    for (int a = 0; a < D; a++) s.v[a] += q * b[j][a];
  }
  return s;
}

// h_i = sum_j w_ij x_ij - F m_i (F the least-squares gradient of i)
template <int D, class Fam, class Pos>
inline Vec<D> nonaffine_moment(const Fam &fam, const Pos &pos, int i, const Mat<D> &F,
                               const Vec<D> &m)
{
  Vec<D> h{};
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double dx[D];
    pos.template current<D>(i, fam.code(i, c), dx);
    const double w = fam.w[c];
    for (int a = 0; a < D; a++) h.v[a] += w * dx[a];
  }
  const Vec<D> Fm = F * m;
  for (int a = 0; a < D; a++) h.v[a] -= Fm.v[a];
  return h;
}

// F + h (x) b
template <int D> inline Mat<D> corrected_gradient(const Mat<D> &F, const Vec<D> &h, const Vec<D> &b)
{
  Mat<D> G = F;
  for (int a = 0; a < D; a++)
    for (int q = 0; q < D; q++) G.a[a][q] += h.v[a] * b.v[q];
  return G;
}

// The correction's pair force on i (minus on j): w [(1 - X . c_i) beta_i - (1 + X . c_j) beta_j]
template <int D>
inline void transition_pair_force(const double *beta_i, const double *c_i, const double *beta_j,
                                  const double *c_j, double w, const double *X, double *f)
{
  double xi = 0.0, xj = 0.0;
  for (int a = 0; a < D; a++) {
    xi += X[a] * c_i[a];
    xj += X[a] * c_j[a];
  }
  for (int a = 0; a < D; a++) f[a] = w * ((1.0 - xi) * beta_i[a] - (1.0 + xj) * beta_j[a]);
}

// The correction's forces on the particles 0..n-1 that active(i) selects (beta and c: rows of
// 3, owned and ghost); with VIRIAL, pair(i, dx, fij) sees each of them.
template <int D, bool VIRIAL, class Fam, class Pos, class Active, class Pair>
inline void transition_forces(int n, const Fam &fam, const Pos &pos, const double *const *beta,
                              const double *const *c, double *const *f, Active &&active,
                              Pair &&pair)
{
  for (int i = 0; i < n; i++) {
    if (!active(i)) continue;
    double fi[D] = {};
    for (int k = fam.begin(i); k < fam.end(i); k++) {
      const int code = fam.code(i, k);
      const int j = pos.index(code);
      double X[D], dx[D];
      pos.template reference<D>(i, code, X);
      double fij[D];
      transition_pair_force<D>(beta[i], c[i], beta[j], c[j], fam.w[k], X, fij);
      for (int a = 0; a < D; a++) fi[a] += fij[a];
      if constexpr (VIRIAL) {
        pos.template current<D>(i, code, dx);
        pair(i, dx, fij);
      }
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
}

} // namespace mps
