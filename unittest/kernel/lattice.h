// Shared helpers for the kernel unit tests: regular and jittered lattices, particle families
// (all neighbours within re, with their pair vectors and weights in the layout the kernels take),
// and a few small-matrix utilities. Everything random takes an explicit seed.
#pragma once

#include "kernel/discretisation/family_loops.h"
#include "operators.h"
#include "kernel/math/small_matrix.h"
#include "kernel/discretisation/weight.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mps_test {

using mps::Mat;
using mps::Vec;

// Positions are small-matrix vectors (aggregates: Point<2>{x, y}).
template <int D> using Point = mps::Vec<D>;

const double pi = std::acos(-1.0);

// Rows of D doubles with exactly the type the kernels take (const double (*)[D]).
template <int D> using Rows = std::unique_ptr<double[][D]>;
template <int D> Rows<D> make_rows(std::size_t n)
{
  return Rows<D>(new double[n][D]());
}

// ---------------------------------------------------------------------------------------------
// Lattices

template <int D> struct Lattice {
  static constexpr int dim = D;
  std::vector<Point<D>> X;   // site positions
  std::vector<double> depth; // distance of the regular site to the lattice's bounding box
  double l0 = 1.0;           // spacing
  std::size_t size() const { return X.size(); }
};

namespace detail {
template <int D> void compute_depth(Lattice<D> &lat)
{
  Point<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = 1e300;
    hi[a] = -1e300;
  }
  for (const auto &p : lat.X)
    for (int a = 0; a < D; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  lat.depth.assign(lat.X.size(), 1e300);
  for (std::size_t i = 0; i < lat.X.size(); ++i)
    for (int a = 0; a < D; ++a)
      lat.depth[i] = std::min({lat.depth[i], lat.X[i][a] - lo[a], hi[a] - lat.X[i][a]});
}
} // namespace detail

inline Lattice<2> square_lattice(int nx, int ny, double l0, Point<2> origin = {0.0, 0.0})
{
  Lattice<2> lat;
  lat.l0 = l0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) lat.X.push_back({origin[0] + i * l0, origin[1] + j * l0});
  detail::compute_depth(lat);
  return lat;
}

// Triangular (hexagonal close-packed) lattice: rows sqrt(3)/2 l0 apart, odd rows shifted l0/2.
inline Lattice<2> hexagonal_lattice(int nx, int ny, double l0, Point<2> origin = {0.0, 0.0})
{
  Lattice<2> lat;
  lat.l0 = l0;
  const double dy = 0.5 * std::sqrt(3.0) * l0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      lat.X.push_back({origin[0] + (i + 0.5 * (j % 2)) * l0, origin[1] + j * dy});
  detail::compute_depth(lat);
  return lat;
}

inline Lattice<3> cubic_lattice(int nx, int ny, int nz, double l0,
                                Point<3> origin = {0.0, 0.0, 0.0})
{
  Lattice<3> lat;
  lat.l0 = l0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        lat.X.push_back({origin[0] + i * l0, origin[1] + j * l0, origin[2] + k * l0});
  detail::compute_depth(lat);
  return lat;
}

// Moves every coordinate by a uniform random amount in [-fraction l0, fraction l0]. depth keeps
// describing the regular site, so "surface" and "interior" keep meaning the same particles.
template <int D> Lattice<D> jittered(Lattice<D> lat, double fraction, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-fraction * lat.l0, fraction * lat.l0);
  for (auto &p : lat.X)
    for (int a = 0; a < D; ++a) p[a] += u(rng);
  return lat;
}

// ---------------------------------------------------------------------------------------------
// Families

template <int D> struct Family {
  std::vector<std::size_t> j; // neighbour indices
  Rows<D> X;                  // reference pair vectors X_j - X_i
  std::vector<double> w;      // weights w(|X_ij|)
  std::size_t size() const { return j.size(); }
  mps::Neighbourhood<D> nb() const { return {X.get(), w.data(), j.size()}; }
};

// All pairs with |X_j - X_i| < re (brute force; the test clusters are small).
template <int D>
std::vector<Family<D>> build_families(const std::vector<Point<D>> &X, double re,
                                      mps::WeightKind kind = mps::WeightKind::standard)
{
  const std::size_t n = X.size();
  std::vector<Family<D>> fam(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> js;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double r2 = 0.0;
      for (int a = 0; a < D; ++a) r2 += (X[j][a] - X[i][a]) * (X[j][a] - X[i][a]);
      if (r2 < re * re) js.push_back(j);
    }
    Family<D> &f = fam[i];
    f.j = js;
    f.X = make_rows<D>(js.size());
    f.w.resize(js.size());
    for (std::size_t m = 0; m < js.size(); ++m) {
      double r2 = 0.0;
      for (int a = 0; a < D; ++a) {
        f.X[m][a] = X[js[m]][a] - X[i][a];
        r2 += f.X[m][a] * f.X[m][a];
      }
      f.w[m] = mps::weight(kind, std::sqrt(r2), re);
    }
  }
  return fam;
}

// The families as the pair style's cache holds them (a compressed row over particle indices,
// src/kernel/discretisation/family_loops.h), with the row pointers of the reference positions X: what the
// family loops of the kernels take.
template <int D> struct Cache {
  std::vector<int> offset, j;
  std::vector<double> w, r0;
  std::vector<const double *> x0;
  Cache(const std::vector<Family<D>> &fam, const std::vector<Point<D>> &X)
  {
    offset.push_back(0);
    for (const auto &f : fam) {
      for (std::size_t m = 0; m < f.size(); ++m) {
        j.push_back(static_cast<int>(f.j[m]));
        w.push_back(f.w[m]);
        double r2 = 0.0;
        for (int a = 0; a < D; ++a) r2 += f.X[m][a] * f.X[m][a];
        r0.push_back(std::sqrt(r2));
      }
      offset.push_back(static_cast<int>(j.size()));
    }
    for (const auto &p : X) x0.push_back(p.v);
  }
  mps::FamilyView<double> view() const { return {offset.data(), j.data(), w.data(), r0.data()}; }
  // positions x (rows kept in `rows`, which must outlive the result)
  mps::Positions<false> positions(const std::vector<Point<D>> &x,
                                  std::vector<const double *> &rows) const
  {
    rows.clear();
    for (const auto &p : x) rows.push_back(p.v);
    return {rows.data(), x0.data(), nullptr, nullptr};
  }
};

// Force rows for the family loops (f[i] points at forces[i]).
template <int D> std::vector<double *> force_rows(std::vector<Point<D>> &forces)
{
  std::vector<double *> rows;
  for (auto &p : forces) rows.push_back(p.v);
  return rows;
}

// Particles whose family is complete: on a regular lattice, those with the largest family.
template <int D> std::vector<bool> complete_families(const std::vector<Family<D>> &fam)
{
  std::size_t most = 0;
  for (const auto &f : fam) most = std::max(most, f.size());
  std::vector<bool> full(fam.size());
  for (std::size_t i = 0; i < fam.size(); ++i) full[i] = fam[i].size() == most;
  return full;
}

// Particles whose every neighbour has a complete family ("whole family interior").
template <int D>
std::vector<bool> deep_interior(const std::vector<Family<D>> &fam, const std::vector<bool> &full)
{
  std::vector<bool> deep(fam.size());
  for (std::size_t i = 0; i < fam.size(); ++i) {
    deep[i] = full[i];
    for (std::size_t j : fam[i].j) deep[i] = deep[i] && full[j];
  }
  return deep;
}

// Outermost layer of sites (depth below 0.6 l0 catches the half-shifted rows of the hexagonal
// lattice too).
template <int D> std::vector<bool> surface_sites(const Lattice<D> &lat)
{
  std::vector<bool> s(lat.size());
  for (std::size_t i = 0; i < lat.size(); ++i) s[i] = lat.depth[i] < 0.6 * lat.l0;
  return s;
}

inline std::size_t count(const std::vector<bool> &flags)
{
  return static_cast<std::size_t>(std::count(flags.begin(), flags.end(), true));
}

// ---------------------------------------------------------------------------------------------
// Small-matrix helpers

template <int D> double frobenius(const Mat<D> &A)
{
  return std::sqrt(mps::contract(A, A));
}

template <int D> double norm(const Vec<D> &v)
{
  double s = 0.0;
  for (int a = 0; a < D; ++a) s += v[a] * v[a];
  return std::sqrt(s);
}

template <int D> double max_abs(const Mat<D> &A)
{
  double m = 0.0;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) m = std::max(m, std::fabs(A[a][b]));
  return m;
}

// Entries uniform in [-scale, scale].
template <int D> Mat<D> random_matrix(std::mt19937 &rng, double scale = 1.0)
{
  std::uniform_real_distribution<double> u(-scale, scale);
  Mat<D> A;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) A[a][b] = u(rng);
  return A;
}

template <int D> Vec<D> random_vec(std::mt19937 &rng, double scale = 1.0)
{
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec<D> v;
  for (int a = 0; a < D; ++a) v[a] = u(rng);
  return v;
}

template <int D> Mat<D> sym(const Mat<D> &A)
{
  return 0.5 * (A + mps::transpose(A));
}

template <int D> Mat<D> dev(const Mat<D> &A)
{
  Mat<D> B = A;
  const double t = mps::trace(A) / D;
  for (int a = 0; a < D; ++a) B[a][a] -= t;
  return B;
}

inline Mat<2> rotation(double angle)
{
  Mat<2> Q;
  Q[0][0] = std::cos(angle);
  Q[0][1] = -std::sin(angle);
  Q[1][0] = std::sin(angle);
  Q[1][1] = std::cos(angle);
  return Q;
}

// Rotation by angle about a (not necessarily unit) axis, by Rodrigues' formula.
inline Mat<3> rotation(const Vec<3> &axis, double angle)
{
  const double n = norm(axis);
  const double k[3] = {axis[0] / n, axis[1] / n, axis[2] / n};
  const double c = std::cos(angle), s = std::sin(angle);
  Mat<3> Q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) Q[a][b] = (a == b ? c : 0.0) + (1.0 - c) * k[a] * k[b];
  Q[0][1] -= s * k[2];
  Q[0][2] += s * k[1];
  Q[1][0] += s * k[2];
  Q[1][2] -= s * k[0];
  Q[2][0] -= s * k[1];
  Q[2][1] += s * k[0];
  return Q;
}

template <int D> Mat<D> random_rotation(std::mt19937 &rng);
template <> inline Mat<2> random_rotation<2>(std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-pi, pi);
  return rotation(u(rng));
}
template <> inline Mat<3> random_rotation<3>(std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-pi, pi);
  Vec<3> axis = random_vec<3>(rng);
  while (norm(axis) < 0.1) axis = random_vec<3>(rng);
  return rotation(axis, u(rng));
}

// Prints a measured number and attaches it to the test's XML record.
inline void report(const std::string &what, double value)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  std::cout << "[ measured ] " << what << " = " << buf << std::endl;
  std::string key = what;
  for (char &c : key)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  ::testing::Test::RecordProperty(key, buf);
}

} // namespace mps_test
