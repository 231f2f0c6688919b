// The gather loops of the two formulations over a family cache, without LAMMPS: the pair style
// runs them over its cache of local indices, the kernel tests over small clusters. Every sum
// runs over a particle's partners in cache order, so results depend on that order only (the
// pair style keeps it in atom-ID order: bitwise the same on any decomposition).
#pragma once

#include "kernel/discretisation/pairwise.h"
#include "kernel/math/small_matrix.h"
#include "kernel/discretisation/tensor.h"

#include <cmath>

namespace mps {

// The families of particles 0..n-1 as a compressed row: the partners of i are the cache slots c
// in [offset[i], offset[i + 1]), with weight w[c], (pairwise only) reference length r0[c] and
// partner code(i, c). The codes lie in the same compressed row (stride 0), or in rows of
// `stride` slots per particle, the first offset[i + 1] - offset[i] of them used (the pair style
// keeps them in the rows of its partner IDs, which it codes in place: one 4-byte slot per
// partner for both). In axisymmetry a code may be ~j (negative): the mirror image of particle j
// across the axis x = 0 (Positions<..., true> decodes it).
// Weight: the stored type (float in the pair style: half the bytes, and every sum uses the
// stored value, so the operators stay exact).
template <class Weight, class Index = int> struct FamilyView {
  const int *offset = nullptr;
  const Index *j = nullptr;
  const Weight *w = nullptr;
  const double *r0 = nullptr;
  int stride = 0;
  int begin(int i) const { return offset[i]; }
  int end(int i) const { return offset[i + 1]; }
  bool empty(int i) const { return offset[i] == offset[i + 1]; }
  // the codes of i's slots: codes(i)[c] for c in [begin(i), end(i)) (taken once per particle
  // in the loops)
  const Index *codes(int i) const
  {
    return stride ? j + (static_cast<long>(i) * stride - offset[i]) : j;
  }
  int code(int i, int c) const { return static_cast<int>(codes(i)[c]); }
};

// The particle a partner code stands for (itself, or the particle whose mirror image it is).
inline int partner_of(int code)
{
  return code < 0 ? ~code : code;
}

// Current and reference positions (rows, owned and ghost). PERIODIC: reference vectors take
// the minimum image in the box the reference was made in (periodic axes, box lengths prd0).
// AXIS: a partner code ~j stands for the mirror image of j across the axis x = 0, at
// (-x_j, y_j) now and (-X_j, Y_j) in the reference. CONTIGUOUS: the rows of x and x0 (and the
// coefficient rows of the force loops) lie one after the other, as LAMMPS allocates them, so a
// partner's row is found from the first without loading its row pointer (-6 % time in the
// tensor loops, the same arithmetic).
template <bool PERIODIC, bool AXIS = false, bool CONTIGUOUS = false> struct Positions {
  const double *const *x = nullptr;
  const double *const *x0 = nullptr;
  const int *periodic = nullptr;
  const double *prd0 = nullptr;

  // row j of a per-atom array of n columns
  template <int N> static const double *row(const double *const *a, int j)
  {
    if constexpr (CONTIGUOUS)
      return a[0] + N * j;
    else
      return a[j];
  }

  // the particle a partner code stands for, and whether it is its mirror image
  static int index(int code)
  {
    if constexpr (AXIS)
      return partner_of(code);
    else
      return code;
  }
  static bool mirrored(int code) { return AXIS && code < 0; }

  template <int D> void reference(int i, int code, double *X) const
  {
    const int j = index(code);
    const double *rj = row<3>(x0, j), *ri = row<3>(x0, i);
    for (int a = 0; a < D; a++) X[a] = rj[a] - ri[a];
    if (mirrored(code)) X[0] = -rj[0] - ri[0];
    if constexpr (PERIODIC) {
      for (int a = 0; a < D; a++)
        if (periodic[a]) {
          const double L = prd0[a];
          if (X[a] > 0.5 * L)
            X[a] -= L;
          else if (X[a] < -0.5 * L)
            X[a] += L;
        }
    }
  }
  template <int D> void current(int i, int code, double *dx) const
  {
    const int j = index(code);
    const double *rj = row<3>(x, j), *ri = row<3>(x, i);
    for (int a = 0; a < D; a++) dx[a] = rj[a] - ri[a];
    if (mirrored(code)) dx[0] = -rj[0] - ri[0];
  }
};

// The reference moments of particle i's family, over its cached weights: K = sum_j w X (x) X
// (3 x 3, X zero in z in 2D), sum_j w and sum_j w |X|^2.
template <class Fam, class Pos>
inline void family_moments(const Fam &fam, const Pos &pos, int i, Mat<3> &K, double &sum_w,
                           double &sum_wr2)
{
  K = Mat<3>::zero();
  sum_w = 0.0;
  sum_wr2 = 0.0;
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double X[3] = {0.0, 0.0, 0.0};
    pos.template reference<3>(i, fam.code(i, c), X);
    const double r2 = X[0] * X[0] + X[1] * X[1] + X[2] * X[2];
    const double w = fam.w[c];
    sum_w += w;
    sum_wr2 += w * r2;
    accumulate_outer<3>(K, w, X, X);
  }
}

// The stiffness index of particle i's reference family, l0^2 sum_j w_ij^2 |A_i X_ij|^2 (A_i the
// inverse shape tensor, in the first D rows and columns): dF_i / dx_j = w_ij A_i X_ij, so this
// sum measures how hard i's stress pulls on its partners. On a lattice it is about 1 / n; a
// family squeezed or nearly collinear after a reference update makes it large.
template <int D, class Fam, class Pos>
inline double family_stiffness(const Fam &fam, const Pos &pos, int i, const Mat<3> &A, double l0)
{
  double s = 0.0;
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double X[3] = {0.0, 0.0, 0.0};
    pos.template reference<D>(i, fam.code(i, c), X);
    const double w = fam.w[c];
    for (int a = 0; a < D; a++) {
      double ax = 0.0;
      for (int b = 0; b < D; b++) ax += A.a[a][b] * X[b];
      s += w * w * ax * ax;
    }
  }
  return s * l0 * l0;
}

// The reference and current vectors X_ij, x_ij of cache slot c of particle i, whose partner
// has the given code; returns w_ij.
template <int D, class Fam, class Pos>
inline double bond_vectors(const Fam &fam, const Pos &pos, int i, int c, int code, double *X,
                           double *dx)
{
  pos.template reference<D>(i, code, X);
  pos.template current<D>(i, code, dx);
  return fam.w[c];
}

// G_i = sum_j w_ij x_ij (x) X_ij of particle i (F_i = G_i A_i), and with ENERGY also
// sum_j w_ij |x_ij|^2 (the hourglass energy's pair sum).
template <int D, bool ENERGY, class Fam, class Pos>
inline Mat<D> tensor_gather(const Fam &fam, const Pos &pos, int i, double &sum_wx2)
{
  Mat<D> G = Mat<D>::zero();
  sum_wx2 = 0.0;
  const auto *codes = fam.codes(i);
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double X[D], dx[D];
    const double w = bond_vectors<D>(fam, pos, i, c, static_cast<int>(codes[c]), X, dx);
    accumulate_outer<D>(G, w, dx, X);
    if constexpr (ENERGY)
      for (int a = 0; a < D; a++) sum_wx2 += w * dx[a] * dx[a];
  }
  return G;
}

// Force coefficients of the tensor formulation in a row: B (D x D, row-major), then k.
template <int D> inline TensorParticle<D> load_tensor_coefficients(const double *row)
{
  TensorParticle<D> c;
  for (int a = 0; a < D; a++)
    for (int b = 0; b < D; b++) c.B.a[a][b] = row[D * a + b];
  c.k = row[D * D];
  return c;
}
// The coefficients of the mirror image of a particle across the axis, from its row [B, k, k F]
// (axisymmetric rows carry k F): the image's hourglass part -k M F M, and its stress part
// V M P A M with the radial row of opposite sign. The image stands for the material at -R,
// whose weight 2 pi R A in the radial balance is minus the particle's; with it a uniform stress
// with P_rr = P_tt is in equilibrium at the axis too, while the axial row keeps the form that
// conserves axial momentum exactly (doc/theory.md, axisymmetric solids).
inline TensorParticle<2> load_mirror_coefficients(const double *row)
{
  TensorParticle<2> c;
  const double *kF = row + 5;
  // stress part V P A = B + k F, reflected (M S M flips the off-diagonal signs)
  const double s00 = row[0] + kF[0], s01 = -(row[1] + kF[1]);
  const double s10 = -(row[2] + kF[2]), s11 = row[3] + kF[3];
  c.B.a[0][0] = -s00 - kF[0];
  c.B.a[0][1] = -s01 + kF[1];
  c.B.a[1][0] = s10 + kF[2];
  c.B.a[1][1] = s11 - kF[3];
  c.k = row[4];
  return c;
}
template <int D> inline void store_tensor_coefficients(const TensorParticle<D> &c, double *row)
{
  for (int a = 0; a < D; a++)
    for (int b = 0; b < D; b++) row[D * a + b] = c.B.a[a][b];
  row[D * D] = c.k;
}

// Pass 2 of the tensor formulation: f_i += sum_j tensor_pair_force(c_i, c_j) for the particles
// 0..n-1 that skip(i) leaves, from the coefficient rows of both ends (owned and ghost). With
// VIRIAL, pair(i, dx, fij) sees every pair force.
template <int D, bool VIRIAL, class Fam, class Pos, class Skip, class Pair>
inline void tensor_forces(int n, const Fam &fam, const Pos &pos, const double *const *coef,
                          double *const *f, Skip &&skip, Pair &&pair)
{
  for (int i = 0; i < n; i++) {
    if (skip(i)) continue;
    const auto ci = load_tensor_coefficients<D>(coef[i]);
    double fi[D] = {};
    const auto *codes = fam.codes(i);
    for (int c = fam.begin(i); c < fam.end(i); c++) {
      double X[D], dx[D];
      const int code = static_cast<int>(codes[c]);
      const double w = bond_vectors<D>(fam, pos, i, c, code, X, dx);
      TensorParticle<D> cj;
      if constexpr (D == 2) {
        cj = pos.mirrored(code) ? load_mirror_coefficients(coef[pos.index(code)])
                                : load_tensor_coefficients<D>(coef[pos.index(code)]);
      } else {
        cj = load_tensor_coefficients<D>(Pos::template row<D * D + 1>(coef, code));
      }
      double fij[D];
      tensor_pair_force<D>(ci, cj, w, X, dx, fij);
      for (int a = 0; a < D; a++) fi[a] += fij[a];
      if constexpr (VIRIAL) pair(i, dx, fij);
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
}

// The pair strain eps_ij = r / r0 - 1 of cache slot c of particle i (r = |x_ij|, r0 = |X_ij|),
// with r0, r, the weight and x_ij.
template <int D, class Fam, class Pos>
inline double bond_strain(const Fam &fam, const Pos &pos, int i, int c, double &r0, double &r,
                          double &w, double *dx)
{
  pos.template current<D>(i, fam.code(i, c), dx);
  double r2 = 0.0;
  for (int a = 0; a < D; a++) r2 += dx[a] * dx[a];
  r0 = fam.r0[c];
  r = std::sqrt(r2);
  w = fam.w[c];
  return r / r0 - 1.0;
}

// theta_i = (d / n0_i) sum_j w_ij eps_ij, the pairwise formulation's volumetric strain.
template <int D, class Fam, class Pos>
inline double pairwise_dilatation(const Fam &fam, const Pos &pos, int i, double n0)
{
  double sum_we = 0.0;
  for (int c = fam.begin(i); c < fam.end(i); c++) {
    double r0, r, w, dx[D];
    const double eps = bond_strain<D>(fam, pos, i, c, r0, r, w, dx);
    sum_we += w * eps;
  }
  return D * sum_we / n0;
}

// Pass 2 of the pairwise formulation: central pair forces on the particles 0..n-1 that skip(i)
// leaves, from the coefficients (c_vol, c_dev: columns 0 and 1 of coef, owned and ghost) and
// theta of both ends. extension(i, k): the plastic extension of i's k-th bond (0 in elasticity).
template <int D, bool VIRIAL, class Fam, class Pos, class Extension, class Skip, class Pair>
inline void pairwise_forces(int n, const Fam &fam, const Pos &pos, const double *theta,
                            const double *const *coef, Extension &&extension, double *const *f,
                            Skip &&skip, Pair &&pair)
{
  for (int i = 0; i < n; i++) {
    if (skip(i)) continue;
    const PairwiseParticle pi{theta[i], coef[i][0], coef[i][1]};
    double fi[D] = {};
    for (int c = fam.begin(i); c < fam.end(i); c++) {
      const int j = pos.index(fam.code(i, c));
      double r0, r, w, dx[D];
      const double eps = bond_strain<D>(fam, pos, i, c, r0, r, w, dx);
      const double pe = extension(i, c - fam.begin(i));
      const PairwiseParticle pj{0.0, coef[j][0], coef[j][1]};
      const double t = pairwise_pair_tension(pi, pj, w, eps - pe);
      const double s = t / (r0 * r);
      double fij[D];
      for (int a = 0; a < D; a++) {
        fij[a] = s * dx[a];
        fi[a] += fij[a];
      }
      if constexpr (VIRIAL) pair(i, dx, fij);
    }
    for (int a = 0; a < D; a++) f[i][a] += fi[a];
  }
}

} // namespace mps
