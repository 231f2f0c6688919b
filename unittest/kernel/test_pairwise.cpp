// The pairwise formulation of pairwise.h (the paper's model with the consistent d/n0):
//   eps_ij = (|x_ij| - |X_ij|) / |X_ij|,  theta_i = (d/n0_i) sum_j w_ij eps_ij,
//   W_i = K/2 theta_i^2 + mu (d+2)/2 (d/n0_i) sum_j w_ij (eps_ij - theta_i/d)^2,
// with n0_i the particle's own sum of weights. Checked: the continuum energy on a neighbourhood
// with isotropic moments, which bulk modulus K the model needs, the pair force as -dE/dx,
// momentum conservation, and the anisotropy of the square lattice.
#include "lattice.h"

#include "kernel/material/elastic.h"
#include "kernel/discretisation/pairwise.h"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

using namespace mps_test;

namespace {

const double l0 = 1e-3;

template <int D> class PairwiseModel {
 public:
  PairwiseModel(const Lattice<D> &ref, double re, double bulk, double mu)
      : bulk_(bulk), mu_(mu), V_(std::pow(l0, D)), fam_(build_families(ref.X, re)),
        cache_(fam_, ref.X)
  {
    for (const auto &f : fam_) {
      n0_.push_back(mps::number_density(f.nb()));
      std::vector<double> len(f.size());
      for (std::size_t m = 0; m < f.size(); ++m) {
        double r2 = 0.0;
        for (int a = 0; a < D; ++a) r2 += f.X[m][a] * f.X[m][a];
        len[m] = std::sqrt(r2);
      }
      L_.push_back(len);
    }
  }

  const std::vector<Family<D>> &families() const { return fam_; }

  // Pair vector x_ij and pair strain eps_ij of the m-th neighbour of i.
  Point<D> pair(std::size_t i, std::size_t m, const std::vector<Point<D>> &x) const
  {
    Point<D> r;
    for (int a = 0; a < D; ++a) r[a] = x[fam_[i].j[m]][a] - x[i][a];
    return r;
  }
  double strain(std::size_t i, std::size_t m, const std::vector<Point<D>> &x) const
  {
    return (norm(pair(i, m, x)) - L_[i][m]) / L_[i][m];
  }

  // the pair style's loop (family_loops.h)
  double theta(std::size_t i, const std::vector<Point<D>> &x) const
  {
    std::vector<const double *> rows;
    return mps::pairwise_dilatation<D>(cache_.view(), cache_.positions(x, rows),
                                       static_cast<int>(i), n0_[i]);
  }

  double particle_energy(std::size_t i, const std::vector<Point<D>> &x, double bulk) const
  {
    double s2 = 0.0;
    for (std::size_t m = 0; m < fam_[i].size(); ++m) {
      const double e = strain(i, m, x);
      s2 += fam_[i].w[m] * e * e;
    }
    return mps::pairwise_energy(theta(i, x), n0_[i], V_, bulk, mu_, D, s2);
  }
  double particle_energy(std::size_t i, const std::vector<Point<D>> &x) const
  {
    return particle_energy(i, x, bulk_);
  }

  double energy(const std::vector<Point<D>> &x) const
  {
    double E = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) E += particle_energy(i, x);
    return E;
  }

  // f_i = sum_j t_ij / |X_ij| e_ij, e_ij the current unit vector from i to j.
  std::vector<Point<D>> forces(const std::vector<Point<D>> &x) const
  {
    const std::size_t n = x.size();
    std::vector<mps::PairwiseParticle> p(n);
    for (std::size_t i = 0; i < n; ++i)
      p[i] = mps::pairwise_coefficients(theta(i, x), n0_[i], V_, bulk_, mu_, D);
    // pass 2 of the pair style (family_loops.h): coefficient rows c_vol, c_dev
    std::vector<double> theta(n);
    std::vector<std::vector<double>> rows(n);
    std::vector<const double *> coef;
    for (std::size_t i = 0; i < n; ++i) {
      theta[i] = p[i].theta;
      rows[i] = {p[i].c_vol, p[i].c_dev};
      coef.push_back(rows[i].data());
    }
    std::vector<Point<D>> f(n, Point<D>{});
    auto frows = force_rows(f);
    std::vector<const double *> xrows;
    mps::pairwise_forces<D, false>(
        static_cast<int>(n), cache_.view(), cache_.positions(x, xrows), theta.data(), coef.data(),
        [](int, int) { return 0.0; }, frows.data(), [](int) { return false; },
        [](int, const double *, const double *) {});
    return f;
  }

  double volume() const { return V_; }

 private:
  double bulk_, mu_, V_;
  std::vector<Family<D>> fam_;
  Cache<D> cache_;
  std::vector<double> n0_;
  std::vector<std::vector<double>> L_;
};

// The site nearest the centroid (it has a complete family on the lattices used here).
template <int D> std::size_t centre(const Lattice<D> &lat)
{
  Point<D> c{};
  for (const auto &p : lat.X)
    for (int a = 0; a < D; ++a) c[a] += p[a] / lat.size();
  std::size_t best = 0;
  double dmin = 1e300;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    Point<D> d;
    for (int a = 0; a < D; ++a) d[a] = lat.X[i][a] - c[a];
    if (norm(d) < dmin) {
      dmin = norm(d);
      best = i;
    }
  }
  return best;
}

template <int D> std::vector<Point<D>> homogeneous(const Lattice<D> &ref, const Mat<D> &eps)
{
  std::vector<Point<D>> x = ref.X;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Point<D> u = eps * ref.X[i];
    for (int a = 0; a < D; ++a) x[i][a] += u[a];
  }
  return x;
}

// Small-strain continuum energy density with bulk K: K/2 tr(e)^2 + mu dev(e):dev(e).
template <int D> double continuum_energy(const Mat<D> &e, double K, double mu)
{
  const Mat<D> d = dev(e);
  return 0.5 * K * mps::trace(e) * mps::trace(e) + mu * mps::contract(d, d);
}

// Effective uniaxial-strain modulus 2 W / (V eps^2) of particle i along angle phi.
double uniaxial_modulus(const PairwiseModel<2> &model, const Lattice<2> &lat, std::size_t i,
                        double phi)
{
  const double eps = 1e-6;
  const double n[2] = {std::cos(phi), std::sin(phi)};
  Mat<2> e;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) e[a][b] = eps * n[a] * n[b];
  const double W = model.particle_energy(i, homogeneous(lat, e));
  return 2.0 * W / (model.volume() * eps * eps);
}

// x = X + G0 (X - Xc) + a smooth wave + 2% of l0 of noise.
template <int D> std::vector<Point<D>> deform(const Lattice<D> &ref, unsigned seed)
{
  std::mt19937 rng(seed);
  const Mat<D> G0 = random_matrix<D>(rng, 0.05);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Point<D> xc{};
  for (const auto &p : ref.X)
    for (int a = 0; a < D; ++a) xc[a] += p[a] / ref.size();
  std::vector<Point<D>> x = ref.X;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Point<D> d;
    for (int a = 0; a < D; ++a) d[a] = ref.X[i][a] - xc[a];
    const Point<D> g = G0 * d;
    for (int a = 0; a < D; ++a)
      x[i][a] += g[a] + 0.1 * l0 * std::sin(d[(a + 1) % D] / (2 * l0)) + 0.02 * l0 * u(rng);
  }
  return x;
}

mps::ElasticConstants copper(mps::Kinematics k)
{
  return mps::elastic_constants(124e9, 0.34, 8960, k);
}

} // namespace

// On the hexagonal lattice the second and fourth weight moments are isotropic, so the model is
// the isotropic continuum K/2 tr(e)^2 + mu dev(e):dev(e), here with the plane-stress constants
// (whose elastic.h bulk lambda* + mu is the 2D bulk the model needs).
TEST(Pairwise, EnergyMatchesContinuumOnHexagonalLattice)
{
  const auto c = copper(mps::Kinematics::plane_stress);
  for (double re : {2.1, 3.0001}) {
    const auto lat = hexagonal_lattice(16, 18, l0);
    const PairwiseModel<2> model(lat, re * l0, c.bulk, c.mu);
    const std::size_t i = centre(lat);
    ASSERT_GE(lat.depth[i], re * l0);
    std::mt19937 rng(3);
    for (int k = 0; k < 10; ++k) {
      const Mat<2> e = sym(random_matrix<2>(rng, 1e-6));
      const double expected = model.volume() * continuum_energy(e, c.bulk, c.mu);
      EXPECT_NEAR(model.particle_energy(i, homogeneous(lat, e)), expected, 1e-3 * expected)
          << "re = " << re << " l0";
    }
  }
}

// The model is built on the space dimension d: it needs K = lambda + 2 mu / d. elastic.h's bulk
// is that of the law's dimension, lambda + 2 mu / law_dimension: the same in plane stress and 3D,
// but lambda + 2 mu / 3 in plane strain, where the pairwise model needs lambda + mu.
TEST(Pairwise, BulkModulusThePairwiseModelNeeds)
{
  using mps::Kinematics;
  for (Kinematics k : {Kinematics::plane_stress, Kinematics::three_d}) {
    const auto c = copper(k);
    const double needed = c.lambda + 2.0 * c.mu / mps::space_dimension(k);
    EXPECT_NEAR(c.bulk, needed, 1e-14 * needed) << mps::kinematics_name(k);
  }
  const auto c = copper(Kinematics::plane_strain);
  const double needed = c.lambda + c.mu;
  report("plane strain: elastic.h bulk / (lambda + mu)", c.bulk / needed);
  EXPECT_NEAR(needed - c.bulk, c.mu / 3.0, 1e-12 * c.mu) << "elastic.h bulk is lambda + 2 mu/3";

  // The plane-strain continuum energy lambda/2 tr(e)^2 + mu e:e is reproduced with lambda + mu
  // and missed by elastic.h's bulk (by mu/3 in the bulk: 10.7 % for copper).
  const auto lat = hexagonal_lattice(16, 18, l0);
  const PairwiseModel<2> model(lat, 2.1 * l0, needed, c.mu);
  const std::size_t i = centre(lat);
  std::mt19937 rng(4);
  for (int n = 0; n < 5; ++n) {
    const Mat<2> e = sym(random_matrix<2>(rng, 1e-6));
    const auto x = homogeneous(lat, e);
    const double expected = model.volume() * (0.5 * c.lambda * mps::trace(e) * mps::trace(e) +
                                              c.mu * mps::contract(e, e));
    EXPECT_NEAR(model.particle_energy(i, x, needed), expected, 1e-3 * expected);
  }
  const double s = 1e-6; // e = s I: lambda/2 (2s)^2 + mu 2 s^2 = (lambda + mu)/2 (2s)^2
  const auto x = homogeneous(lat, s * Mat<2>::identity());
  const double expected = model.volume() * 0.5 * (c.lambda + c.mu) * 4.0 * s * s;
  const double with_elastic_bulk = model.particle_energy(i, x, c.bulk);
  report("plane strain dilatation: pairwise energy with elastic.h bulk / continuum",
         with_elastic_bulk / expected);
  EXPECT_GT(std::fabs(with_elastic_bulk / expected - 1.0), 0.05);
}

TEST(Pairwise, DilatationEnergyOnCubicLattice)
{
  // A pure dilatation stretches every pair equally, so any lattice gives K/2 (3 s)^2.
  const auto c = copper(mps::Kinematics::three_d);
  const auto lat = cubic_lattice(9, 9, 9, l0);
  for (double re : {2.1, 3.0001}) {
    const PairwiseModel<3> model(lat, re * l0, c.bulk, c.mu);
    const double s = 1e-6;
    const double W = model.particle_energy(centre(lat), homogeneous(lat, s * Mat<3>::identity()));
    const double expected = model.volume() * 0.5 * c.bulk * 9.0 * s * s;
    EXPECT_NEAR(W, expected, 1e-5 * expected);
  }
}

template <int D> void check_forces(const Lattice<D> &ref, const mps::ElasticConstants &c)
{
  const PairwiseModel<D> model(ref, 2.1 * l0, c.bulk, c.mu);
  const auto x = deform(ref, 21);
  const auto f = model.forces(x);
  const double h = 1e-6 * l0;
  double worst = 0.0, fmax = 0.0, dot = 0.0, fd2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    fmax = std::max(fmax, norm(f[i]));
    for (int a = 0; a < D; ++a) {
      auto xp = x, xm = x;
      xp[i][a] += h;
      xm[i][a] -= h;
      const double fd = -(model.energy(xp) - model.energy(xm)) / (2 * h);
      worst = std::max(worst, std::fabs(fd - f[i][a]));
      dot += f[i][a] * fd;
      fd2 += fd * fd;
    }
  }
  ASSERT_GT(fmax, 0.0);
  report("pairwise d=" + std::to_string(D) + ": max |f + dE/dx| / max |f|", worst / fmax);
  EXPECT_LE(worst, 1e-6 * fmax) << "best fit f = " << dot / fd2 << " * (-dE/dx)";
}

TEST(Pairwise, ForceIsMinusEnergyGradient2D)
{
  check_forces(jittered(square_lattice(7, 7, l0, {0.3 * l0, 0.1 * l0}), 0.1, 17),
               copper(mps::Kinematics::plane_stress));
}

TEST(Pairwise, ForceIsMinusEnergyGradient3D)
{
  check_forces(jittered(cubic_lattice(5, 5, 5, l0), 0.1, 18), copper(mps::Kinematics::three_d));
}

template <int D> void check_momentum(const Lattice<D> &ref, const mps::ElasticConstants &c)
{
  const PairwiseModel<D> model(ref, 2.1 * l0, c.bulk, c.mu);
  const auto x = deform(ref, 22);
  const auto f = model.forces(x);
  double total[3] = {0, 0, 0}, torque[3] = {0, 0, 0}, fmax = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double r[3] = {0, 0, 0}, g[3] = {0, 0, 0};
    for (int a = 0; a < D; ++a) {
      r[a] = x[i][a];
      g[a] = f[i][a];
      total[a] += g[a];
    }
    torque[0] += r[1] * g[2] - r[2] * g[1];
    torque[1] += r[2] * g[0] - r[0] * g[2];
    torque[2] += r[0] * g[1] - r[1] * g[0];
    fmax = std::max(fmax, norm(f[i]));
    scale += std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) * norm(f[i]);
  }
  const auto len = [](const double *v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  EXPECT_LE(len(total), 1e-12 * fmax);
  EXPECT_LE(len(torque), 1e-12 * scale);
}

TEST(Pairwise, ForcesConserveLinearAndAngularMomentum)
{
  check_momentum(jittered(square_lattice(7, 7, l0, {2 * l0, -l0}), 0.1, 19),
                 copper(mps::Kinematics::plane_stress));
  check_momentum(jittered(cubic_lattice(5, 5, 5, l0, {l0, 2 * l0, -l0}), 0.1, 20),
                 copper(mps::Kinematics::three_d));
}

// The square lattice's fourth weight moment is only cubic: the uniaxial modulus along x and
// along 45 degrees differ. The hexagonal lattice is isotropic (both equal K + mu).
TEST(Pairwise, SquareLatticeAnisotropy)
{
  const auto c = copper(mps::Kinematics::plane_stress);
  const double isotropic = c.bulk + c.mu; // lambda* + 2 mu
  report("isotropic uniaxial-strain modulus lambda* + 2 mu [Pa]", isotropic);
  for (double re : {2.1, 3.0001}) {
    const std::string tag = "re=" + std::to_string(re).substr(0, 6) + "l0";
    const auto hex = hexagonal_lattice(16, 18, l0);
    const PairwiseModel<2> mh(hex, re * l0, c.bulk, c.mu);
    const double h0 = uniaxial_modulus(mh, hex, centre(hex), 0.0);
    const double h45 = uniaxial_modulus(mh, hex, centre(hex), 0.25 * pi);
    EXPECT_NEAR(h0, isotropic, 1e-4 * isotropic) << tag;
    EXPECT_NEAR(h45, isotropic, 1e-4 * isotropic) << tag;

    const auto sq = square_lattice(15, 15, l0);
    const PairwiseModel<2> ms(sq, re * l0, c.bulk, c.mu);
    const std::size_t i = centre(sq);
    ASSERT_GE(sq.depth[i], re * l0);
    const double m0 = uniaxial_modulus(ms, sq, i, 0.0);
    const double m45 = uniaxial_modulus(ms, sq, i, 0.25 * pi);
    report("square " + tag + ": M(0 deg) / (lambda* + 2 mu)", m0 / isotropic);
    report("square " + tag + ": M(45 deg) / (lambda* + 2 mu)", m45 / isotropic);
    report("square " + tag + ": M(0 deg) / M(45 deg)", m0 / m45);
    EXPECT_GT(std::fabs(m0 / m45 - 1.0), 1e-3) << tag << ": the square lattice looked isotropic";
  }
}
