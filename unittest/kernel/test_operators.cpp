// MPS operators on linear fields u = G x + c and phi = g.x + c, on 2D square, 2D hexagonal and
// 3D simple-cubic lattices (spacing l0, re = 2.1 l0 and 3.0001 l0), regular and jittered by 10%
// of l0:
//   plain MPS (coefficient d/n0, n0 = the particle's own number density) is exact only on
//   symmetric interior neighbourhoods; the corrected forms are exact everywhere.
#include "lattice.h"

#include "operators.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <type_traits>

using namespace mps_test;

namespace {

const double l0 = 1e-3;
const double jitter_fraction = 0.1;
const unsigned jitter_seed = 20250204;
const unsigned field_seed = 1234;

enum class Kind { square, hexagonal, cubic };

struct Case {
  Kind kind;
  double re_over_l0;
  const char *name;
};

// Readable parameter labels in gtest and ctest output.
void PrintTo(const Case &c, std::ostream *os)
{
  *os << c.name;
}

std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  return info.param.name;
}

// One lattice, regular and jittered, with families and the particle classes.
template <int D> struct Setup {
  static constexpr int dim = D;
  std::string name;
  Lattice<D> regular, jittered;
  std::vector<Family<D>> fam_regular, fam_jittered;
  std::vector<bool> interior; // complete family on the regular lattice
  std::vector<bool> surface;  // outermost layer
};

template <int D> Setup<D> make_setup(const Case &c)
{
  Setup<D> s;
  s.name = c.name;
  if constexpr (D == 2) {
    s.regular = c.kind == Kind::square ? square_lattice(12, 12, l0, {0.37 * l0, -0.21 * l0})
                                       : hexagonal_lattice(12, 13, l0, {0.37 * l0, -0.21 * l0});
  } else {
    s.regular = cubic_lattice(8, 8, 8, l0, {0.37 * l0, -0.21 * l0, 0.05 * l0});
  }
  s.jittered = jittered(s.regular, jitter_fraction, jitter_seed);
  const double re = c.re_over_l0 * l0;
  s.fam_regular = build_families(s.regular.X, re);
  s.fam_jittered = build_families(s.jittered.X, re);
  s.interior = complete_families(s.fam_regular);
  s.surface = surface_sites(s.regular);
  return s;
}

template <class Fn> void with_setup(const Case &c, Fn fn)
{
  if (c.kind == Kind::cubic)
    fn(make_setup<3>(c));
  else
    fn(make_setup<2>(c));
}

// Per-particle relative errors of the operators on random linear fields.
struct Errors {
  double div = 0, grad = 0;                    // plain MPS
  double cdiv = 0, cgrad_u = 0, cgrad_phi = 0; // corrected
  bool shape_ok = false;
};

template <int D>
std::vector<Errors> operator_errors(const Lattice<D> &lat, const std::vector<Family<D>> &fam)
{
  std::mt19937 rng(field_seed);
  const Mat<D> G = random_matrix<D>(rng);
  const Vec<D> c = random_vec<D>(rng, l0);
  const Vec<D> g = random_vec<D>(rng);
  const double c0 = 0.3 * l0;

  const std::size_t n = lat.size();
  std::vector<Vec<D>> u(n);
  std::vector<double> phi(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = lat.X[i][a];
    u[i] = G * x;
    phi[i] = c0;
    for (int a = 0; a < D; ++a) {
      u[i][a] += c[a];
      phi[i] += g[a] * x[a];
    }
  }
  const double nG = frobenius(G), ng = norm(g);

  std::vector<Errors> err(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Family<D> &f = fam[i];
    auto du = make_rows<D>(f.size());
    std::vector<double> dphi(f.size());
    for (std::size_t m = 0; m < f.size(); ++m) {
      for (int a = 0; a < D; ++a) du[m][a] = u[f.j[m]][a] - u[i][a];
      dphi[m] = phi[f.j[m]] - phi[i];
    }
    const auto nb = f.nb();
    const double n0 = mps::number_density(nb);
    Errors &e = err[i];
    e.div = std::fabs(mps::mps_divergence(nb, du.get(), n0) - mps::trace(G)) / nG;
    Vec<D> dg = mps::mps_gradient(nb, dphi.data(), n0);
    for (int a = 0; a < D; ++a) dg[a] -= g[a];
    e.grad = norm(dg) / ng;

    Mat<D> A;
    e.shape_ok = mps::shape_inverse(nb, A);
    if (!e.shape_ok) continue;
    e.cdiv = std::fabs(mps::corrected_divergence(nb, du.get(), A) - mps::trace(G)) / nG;
    e.cgrad_u = frobenius(mps::corrected_gradient(nb, du.get(), A) - G) / nG;
    Vec<D> cg = mps::corrected_gradient(nb, dphi.data(), A);
    for (int a = 0; a < D; ++a) cg[a] -= g[a];
    e.cgrad_phi = norm(cg) / ng;
  }
  return err;
}

struct MaxErrors {
  double div = 0, grad = 0, cdiv = 0, cgrad_u = 0, cgrad_phi = 0;
  std::size_t n = 0;
};

// Maximum errors over the particles with flag set (all particles for an empty flag vector).
MaxErrors max_over(const std::vector<Errors> &err, const std::vector<bool> &flag = {})
{
  MaxErrors m;
  for (std::size_t i = 0; i < err.size(); ++i) {
    if (!flag.empty() && !flag[i]) continue;
    ++m.n;
    m.div = std::max(m.div, err[i].div);
    m.grad = std::max(m.grad, err[i].grad);
    m.cdiv = std::max(m.cdiv, err[i].cdiv);
    m.cgrad_u = std::max(m.cgrad_u, err[i].cgrad_u);
    m.cgrad_phi = std::max(m.cgrad_phi, err[i].cgrad_phi);
  }
  return m;
}

class Operators : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(Operators, PlainMpsExactOnRegularInterior)
{
  with_setup(GetParam(), [](const auto &s) {
    const auto m = max_over(operator_errors(s.regular, s.fam_regular), s.interior);
    ASSERT_GT(m.n, 0u) << "no interior particle: the lattice is too small for re";
    EXPECT_LE(m.div, 1e-12) << s.name;
    EXPECT_LE(m.grad, 1e-12) << s.name;
  });
}

TEST_P(Operators, PlainMpsInexactAtSurface)
{
  with_setup(GetParam(), [](const auto &s) {
    const auto m = max_over(operator_errors(s.regular, s.fam_regular), s.surface);
    ASSERT_GT(m.n, 0u);
    report(s.name + " regular surface: max rel error MPS divergence", m.div);
    report(s.name + " regular surface: max rel error MPS gradient", m.grad);
    EXPECT_GT(m.div, 1e-6);
    EXPECT_GT(m.grad, 1e-6);
  });
}

TEST_P(Operators, PlainMpsInexactOnJitteredLattice)
{
  with_setup(GetParam(), [](const auto &s) {
    const auto err = operator_errors(s.jittered, s.fam_jittered);
    const auto in = max_over(err, s.interior);
    const auto all = max_over(err);
    ASSERT_GT(in.n, 0u);
    report(s.name + " jittered interior: max rel error MPS divergence", in.div);
    report(s.name + " jittered interior: max rel error MPS gradient", in.grad);
    report(s.name + " jittered all: max rel error MPS divergence", all.div);
    report(s.name + " jittered all: max rel error MPS gradient", all.grad);
    EXPECT_GT(in.div, 1e-6);
    EXPECT_GT(in.grad, 1e-6);
  });
}

TEST_P(Operators, CorrectedExactForEveryParticle)
{
  with_setup(GetParam(), [](const auto &s) {
    for (bool jit : {false, true}) {
      const auto err = jit ? operator_errors(s.jittered, s.fam_jittered)
                           : operator_errors(s.regular, s.fam_regular);
      for (std::size_t i = 0; i < err.size(); ++i) ASSERT_TRUE(err[i].shape_ok) << "particle " << i;
      const auto m = max_over(err);
      const std::string what = s.name + (jit ? " jittered" : " regular");
      report(what + ": max rel error corrected gradient", std::max(m.cgrad_u, m.cgrad_phi));
      EXPECT_LE(m.cdiv, 1e-12) << what;
      EXPECT_LE(m.cgrad_u, 1e-12) << what;
      EXPECT_LE(m.cgrad_phi, 1e-12) << what;
    }
  });
}

// With n0 the particle's own density, sum_j w X.X / |X|^2 = n0 for any neighbourhood, so a pure
// dilatation u = a x + c has the exact MPS divergence d a even at surfaces and on jittered
// lattices (which is why the inexactness tests above use a general G).
TEST_P(Operators, PlainDivergenceOfPureDilatationExactEverywhere)
{
  with_setup(GetParam(), [](const auto &s) {
    constexpr int D = std::decay_t<decltype(s)>::dim;
    const double a = 0.731;
    for (bool jit : {false, true}) {
      const auto &lat = jit ? s.jittered : s.regular;
      const auto &fam = jit ? s.fam_jittered : s.fam_regular;
      double worst = 0.0;
      for (std::size_t i = 0; i < lat.size(); ++i) {
        auto du = make_rows<D>(fam[i].size());
        for (std::size_t m = 0; m < fam[i].size(); ++m)
          for (int b = 0; b < D; ++b)
            du[m][b] = (a * lat.X[fam[i].j[m]][b] + 0.2 * l0) - (a * lat.X[i][b] + 0.2 * l0);
        const auto nb = fam[i].nb();
        const double div = mps::mps_divergence(nb, du.get(), mps::number_density(nb));
        worst = std::max(worst, std::fabs(div - D * a) / (D * a));
      }
      EXPECT_LE(worst, 1e-12) << s.name << (jit ? " jittered" : " regular");
    }
  });
}

// The paper prints 2d/n0 for the divergence: div(x) then comes out 2d instead of d.
TEST_P(Operators, PaperFactorTwoDOverN0DoublesDivergence)
{
  with_setup(GetParam(), [](const auto &s) {
    constexpr int D = std::decay_t<decltype(s)>::dim;
    double div_paper = 0, div_kernel = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.regular.size(); ++i) {
      if (!s.interior[i]) continue;
      const auto &f = s.fam_regular[i];
      auto du = make_rows<D>(f.size());
      for (std::size_t m = 0; m < f.size(); ++m)
        for (int b = 0; b < D; ++b) du[m][b] = f.X[m][b]; // u = x
      const auto nb = f.nb();
      const double n0 = mps::number_density(nb);
      // mps_divergence multiplies by d/n0; passing n0/2 gives the paper's 2d/n0.
      const double paper = mps::mps_divergence(nb, du.get(), 0.5 * n0);
      const double kernel = mps::mps_divergence(nb, du.get(), n0);
      EXPECT_NEAR(paper, 2.0 * D, 1e-12 * D);
      EXPECT_NEAR(kernel, 1.0 * D, 1e-12 * D);
      div_paper = std::max(div_paper, paper);
      div_kernel = std::max(div_kernel, kernel);
      ++n;
    }
    ASSERT_GT(n, 0u);
    report(s.name + ": div(x) with the paper's 2d/n0 (d = " + std::to_string(D) + ")", div_paper);
    report(s.name + ": div(x) with d/n0", div_kernel);
  });
}

INSTANTIATE_TEST_SUITE_P(Lattices, Operators,
                         ::testing::Values(Case{Kind::square, 2.1, "square_re2p1"},
                                           Case{Kind::square, 3.0001, "square_re3p0001"},
                                           Case{Kind::hexagonal, 2.1, "hexagonal_re2p1"},
                                           Case{Kind::hexagonal, 3.0001, "hexagonal_re3p0001"},
                                           Case{Kind::cubic, 2.1, "cubic_re2p1"},
                                           Case{Kind::cubic, 3.0001, "cubic_re3p0001"}),
                         case_name);

// ---------------------------------------------------------------------------------------------
// shape_inverse on degenerate neighbourhoods

namespace {

template <int D> Family<D> family_from(const std::vector<Point<D>> &X, double re)
{
  Family<D> f;
  f.X = make_rows<D>(X.size());
  for (std::size_t m = 0; m < X.size(); ++m) {
    f.j.push_back(m);
    for (int a = 0; a < D; ++a) f.X[m][a] = X[m][a];
    f.w.push_back(mps::weight<mps::WeightKind::standard>(norm(X[m]), re));
  }
  return f;
}

} // namespace

TEST(ShapeInverse, RejectsCollinearNeighbourhood2D)
{
  // Along a direction that is not a lattice axis, so K is singular only up to rounding.
  const Point<2> e{0.8137, 0.3719};
  std::vector<Point<2>> X;
  for (double t : {-2.0, -1.0, 0.5, 1.0, 1.7}) X.push_back({t * e[0] * l0, t * e[1] * l0});
  const auto f = family_from(X, 3 * l0);
  Mat<2> A = Mat<2>::identity();
  EXPECT_FALSE(mps::shape_inverse(f.nb(), A));
  EXPECT_EQ(A[0][0], 1.0) << "A must be left untouched";
}

TEST(ShapeInverse, RejectsCollinearAndCoplanarNeighbourhoods3D)
{
  const Point<3> e{0.8137, 0.3719, -0.4471}, q{-0.1234, 0.9012, 0.2222};
  std::vector<Point<3>> line, plane;
  for (double t : {-2.0, -1.0, 0.5, 1.0, 1.7}) {
    line.push_back({t * e[0] * l0, t * e[1] * l0, t * e[2] * l0});
    plane.push_back({t * e[0] * l0, t * e[1] * l0, t * e[2] * l0});
    const double s = 1.3 - 0.4 * t;
    plane.push_back({s * q[0] * l0, s * q[1] * l0, s * q[2] * l0});
    plane.push_back(
        {(t * e[0] + s * q[0]) * l0, (t * e[1] + s * q[1]) * l0, (t * e[2] + s * q[2]) * l0});
  }
  Mat<3> A;
  EXPECT_FALSE(mps::shape_inverse(family_from(line, 4 * l0).nb(), A));
  EXPECT_FALSE(mps::shape_inverse(family_from(plane, 4 * l0).nb(), A));
}

TEST(ShapeInverse, InvertsNonDegenerateNeighbourhood)
{
  // Three neighbours: the smallest non-degenerate 2D family; A K must be the identity.
  const std::vector<Point<2>> X{{l0, 0.0}, {0.0, 1.2 * l0}, {-0.7 * l0, -0.9 * l0}};
  const auto f = family_from(X, 2.1 * l0);
  Mat<2> A;
  ASSERT_TRUE(mps::shape_inverse(f.nb(), A));
  Mat<2> K = Mat<2>::zero();
  for (std::size_t m = 0; m < f.size(); ++m)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) K[a][b] += f.w[m] * f.X[m][a] * f.X[m][b];
  EXPECT_LE(max_abs(A * K - Mat<2>::identity()), 1e-14);
}
