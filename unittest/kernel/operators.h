// Reference MPS operators, for the tests: discrete MPS operators on one particle's
// neighbourhood, given the pair vectors X_ij, the weights w_ij and field differences. The
// plain MPS forms (coefficient d/n0, not the paper's 2d/n0) are exact on linear fields only where
// sum_j w X (x) X / |X|^2 = (n0/d) I, i.e. on a symmetric interior neighbourhood; the corrected
// forms use A = (sum_j w X (x) X)^-1 and are exact on linear fields for every non-degenerate
// neighbourhood.
#pragma once

#include "kernel/math/small_matrix.h"

#include <cstddef>

namespace mps {

template <int D> struct Neighbourhood {
  const double (*X)[D]; // pair vectors X_j - X_i
  const double *w;      // weights
  std::size_t n;
};

template <int D> inline double number_density(const Neighbourhood<D> &nb)
{
  double s = 0.0;
  for (std::size_t j = 0; j < nb.n; ++j) s += nb.w[j];
  return s;
}

// MPS divergence of a vector field with differences du_j = u_j - u_i.
template <int D>
inline double mps_divergence(const Neighbourhood<D> &nb, const double (*du)[D], double n0)
{
  double s = 0.0;
  for (std::size_t j = 0; j < nb.n; ++j) {
    double r2 = 0.0, dot = 0.0;
    for (int a = 0; a < D; ++a) {
      r2 += nb.X[j][a] * nb.X[j][a];
      dot += du[j][a] * nb.X[j][a];
    }
    s += nb.w[j] * dot / r2;
  }
  return D * s / n0;
}

// MPS gradient of a scalar field with differences dphi_j = phi_j - phi_i.
template <int D>
inline Vec<D> mps_gradient(const Neighbourhood<D> &nb, const double *dphi, double n0)
{
  Vec<D> g{};
  for (std::size_t j = 0; j < nb.n; ++j) {
    double r2 = 0.0;
    for (int a = 0; a < D; ++a) r2 += nb.X[j][a] * nb.X[j][a];
    const double c = nb.w[j] * dphi[j] / r2;
    for (int a = 0; a < D; ++a) g.v[a] += c * nb.X[j][a];
  }
  for (int a = 0; a < D; ++a) g.v[a] *= D / n0;
  return g;
}

// Shape tensor K = sum_j w X (x) X and its inverse A; false for a degenerate neighbourhood.
template <int D> inline bool shape_inverse(const Neighbourhood<D> &nb, Mat<D> &A)
{
  Mat<D> K = Mat<D>::zero();
  for (std::size_t j = 0; j < nb.n; ++j)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) K.a[a][b] += nb.w[j] * nb.X[j][a] * nb.X[j][b];
  return invert(K, A);
}

// Corrected gradient of a vector field: grad u = (sum_j w du (x) X) A (exact on linear u).
template <int D>
inline Mat<D> corrected_gradient(const Neighbourhood<D> &nb, const double (*du)[D], const Mat<D> &A)
{
  Mat<D> G = Mat<D>::zero();
  for (std::size_t j = 0; j < nb.n; ++j)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) G.a[a][b] += nb.w[j] * du[j][a] * nb.X[j][b];
  return G * A;
}

// Corrected gradient of a scalar field.
template <int D>
inline Vec<D> corrected_gradient(const Neighbourhood<D> &nb, const double *dphi, const Mat<D> &A)
{
  Vec<D> g{};
  for (std::size_t j = 0; j < nb.n; ++j)
    for (int a = 0; a < D; ++a) g.v[a] += nb.w[j] * dphi[j] * nb.X[j][a];
  Vec<D> r{};
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) r.v[a] += g.v[b] * A.a[b][a];
  return r;
}

template <int D>
inline double corrected_divergence(const Neighbourhood<D> &nb, const double (*du)[D],
                                   const Mat<D> &A)
{
  return trace(corrected_gradient(nb, du, A));
}

} // namespace mps
