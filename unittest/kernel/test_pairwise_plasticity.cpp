// Bond plasticity of the pairwise formulation (pairwise_plasticity.h) on neighbourhoods with
// isotropic moments (a hexagonal-lattice family in 2D, two icosahedral shells in 3D), with the
// bond update the pair style applies, p_ij += delta (e_ij - p_ij): no plastic flow below the
// flow stress, and the equivalent stress is the uniaxial stress in d dimensions; a plastic
// return lands on the hardening curve for tabulated, linear, perfect and Johnson-Cook flow;
// against CurveHardening target by target, and against J2's radial return in 3D; the
// weighted sum of the bond plastic extensions stays zero and the return is radial bond by bond;
// a load-unload-reload-reverse cycle (monotone plastic strain, elastic unloading with the initial
// modulus, memory of the flow stress), symmetry between tension and compression, and
// step-size independence under proportional loading.
#include "lattice.h"

#include "kernel/material/hardening.h"
#include "kernel/material/j2.h"
#include "kernel/material/material_file.h"
#include "kernel/material/pairwise_plasticity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace mps_test;

namespace {

// Copper.
const double youngs = 124e9, poisson = 0.34;
const double mu = youngs / (2.0 * (1.0 + poisson));
const double l0 = 1e-4;

// h = 2 d mu / (d - 1): the stiffness of the equivalent stress against plastic strain.
double h_of(int d)
{
  return 2.0 * d / (d - 1) * mu;
}
double cd_of(int d)
{
  return std::sqrt(double(d) / (d - 1));
}

// ---------------------------------------------------------------------------------------------
// Hardening laws as callables law(alpha_n, dalpha, sigma_y, dsigma_y/ddalpha).

struct LinearLaw {
  double sy0, H; // H = 0: perfect plasticity
  void operator()(double alpha_n, double da, double &sy, double &dsy) const
  {
    sy = sy0 + H * (alpha_n + da);
    dsy = H;
  }
};

std::vector<mps::CurvePoint> copper_curve()
{
  return {{75e6 / youngs, 75e6}, {0.01, 120e6}, {0.05, 180e6}, {0.10, 220e6}, {0.20, 250e6}};
}

// As the pair style evaluates the curve: h.eval(alpha_n + da).
struct TabulatedLaw {
  mps::CurveHardening h{copper_curve(), youngs};
  void operator()(double alpha_n, double da, double &sy, double &dsy) const
  {
    h.eval(alpha_n + da, sy, dsy);
  }
};

// As the pair style evaluates Johnson-Cook: increment(alpha_n, dt, T)(da).
struct JohnsonCookLaw {
  mps::JohnsonCookHardening h;
  double dt = 1e-7, T = 400.0;
  JohnsonCookLaw()
  {
    h.p = {90e6, 292e6, 0.31, 0.025, 1.09, 1.0};
    h.T_ref = 298.0;
    h.T_melt = 1356.0;
  }
  void operator()(double alpha_n, double da, double &sy, double &dsy) const
  {
    h.increment(alpha_n, dt, T)(da, sy, dsy);
  }
};

const LinearLaw perfect{75e6, 0.0};
const LinearLaw linear{75e6, 1e9};

template <class Law> double flow_stress(const Law &law, double alpha_n, double da)
{
  double sy, dsy;
  law(alpha_n, da, sy, dsy);
  return sy;
}

template <class Law>
mps::PairwisePlasticResult pairwise_return(const Law &law, double alpha_n, double sum_w_ee,
                                           double n0, int d)
{
  auto flow = [&law, alpha_n](double da, double &sy, double &dsy) { law(alpha_n, da, sy, dsy); };
  return mps::pairwise_return(sum_w_ee, n0, d, mu, flow);
}

// ---------------------------------------------------------------------------------------------
// Neighbourhoods: unit pair directions n_j and weights w_j.

template <int D> struct Neighbours {
  std::vector<Vec<D>> n;
  std::vector<double> w;
  double n0 = 0.0;
  std::size_t size() const { return w.size(); }
};

// The family of the deepest site of a hexagonal lattice within re = 2.1 l0: three full shells
// of six neighbours (l0, sqrt(3) l0, 2 l0), isotropic up to the fifth moment.
Neighbours<2> hexagonal_neighbours()
{
  const auto lat = hexagonal_lattice(16, 18, l0);
  const std::size_t i = std::max_element(lat.depth.begin(), lat.depth.end()) - lat.depth.begin();
  const auto fam = build_families(lat.X, 2.1 * l0);
  Neighbours<2> nb;
  for (std::size_t m = 0; m < fam[i].size(); ++m) {
    const Vec<2> x = {fam[i].X[m][0], fam[i].X[m][1]};
    nb.n.push_back({x[0] / norm(x), x[1] / norm(x)});
    nb.w.push_back(fam[i].w[m]);
    nb.n0 += fam[i].w[m];
  }
  return nb;
}

// Two icosahedra (radius l0, and 1.6 l0 turned by a random rotation), weights of re = 2.1 l0:
// each is a spherical 5-design, so the moments are isotropic up to the fifth.
Neighbours<3> icosahedral_neighbours()
{
  const double g = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Vec<3>> ico;
  for (double a : {-1.0, 1.0})
    for (double b : {-g, g}) {
      ico.push_back({0.0, a, b});
      ico.push_back({a, b, 0.0});
      ico.push_back({b, 0.0, a});
    }
  std::mt19937 rng(3);
  const Mat<3> Q = random_rotation<3>(rng);
  Neighbours<3> nb;
  for (double radius : {1.0, 1.6}) {
    const double w = mps::weight(mps::WeightKind::standard, radius * l0, 2.1 * l0);
    for (const Vec<3> &v : ico) {
      Vec<3> u = radius == 1.0 ? v : Q * v;
      const double len = norm(u);
      for (int a = 0; a < 3; ++a) u[a] /= len;
      nb.n.push_back(u);
      nb.w.push_back(w);
      nb.n0 += w;
    }
  }
  return nb;
}

template <int D> Neighbours<D> isotropic_neighbours();
template <> Neighbours<2> isotropic_neighbours<2>()
{
  return hexagonal_neighbours();
}
template <> Neighbours<3> isotropic_neighbours<3>()
{
  return icosahedral_neighbours();
}

// The deviatoric pair extensions e_j = eps_j - theta / d of the small homogeneous strain E
// (eps_j = n_j . E n_j, theta = (d / n0) sum_j w_j eps_j).
template <int D> std::vector<double> extensions(const Neighbours<D> &nb, const Mat<D> &E)
{
  std::vector<double> eps(nb.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < nb.size(); ++j) {
    const Vec<D> En = E * nb.n[j];
    eps[j] = 0.0;
    for (int a = 0; a < D; ++a) eps[j] += nb.n[j][a] * En[a];
    sum += nb.w[j] * eps[j];
  }
  const double theta = D * sum / nb.n0;
  for (double &e : eps) e -= theta / D;
  return eps;
}

// The isochoric uniaxial strain d/(d-1) dev(e1 e1) = diag(1, -1/(d-1), ...): its equivalent
// strain sqrt((d-1)/d) |dev| is 1, so the elastic equivalent stress of s U is h s.
template <int D> Mat<D> uniaxial_direction()
{
  Mat<D> U = Mat<D>::zero();
  U[0][0] = 1.0;
  for (int a = 1; a < D; ++a) U[a][a] = -1.0 / (D - 1);
  return U;
}

template <int D> Mat<D> scaled(const Mat<D> &A, double s)
{
  return s * A;
}

// One particle of a homogeneous body: its bonds' plastic extensions and its plastic strain.
// A homogeneous state gives both ends of a bond the same return, so the pair style's mean of
// the two returns is the particle's own: p_j += delta (e_j - p_j).
template <int D> class BondParticle {
 public:
  explicit BondParticle(const Neighbours<D> &nb) : nb_(nb), p_(nb.size(), 0.0) {}

  double sum_w_ee(const std::vector<double> &e) const
  {
    double s = 0.0;
    for (std::size_t j = 0; j < nb_.size(); ++j) s += nb_.w[j] * (e[j] - p_[j]) * (e[j] - p_[j]);
    return s;
  }
  // equivalent stress c_d 2 mu |dev eps_e| from the bonds' elastic extensions
  double q(const std::vector<double> &e) const
  {
    return cd_of(D) * 2.0 * mu * std::sqrt(0.5 * (D + 2) * D / nb_.n0 * sum_w_ee(e));
  }
  // equivalent plastic strain sqrt((d-1)/d) |P| of the bonds' plastic extensions
  double plastic_strain() const
  {
    double s = 0.0;
    for (std::size_t j = 0; j < nb_.size(); ++j) s += nb_.w[j] * p_[j] * p_[j];
    return std::sqrt(double(D - 1) / D) * std::sqrt(0.5 * (D + 2) * D / nb_.n0 * s);
  }
  double sum_w_p() const
  {
    double s = 0.0;
    for (std::size_t j = 0; j < nb_.size(); ++j) s += nb_.w[j] * p_[j];
    return s;
  }
  double sum_w_abs_p() const
  {
    double s = 0.0;
    for (std::size_t j = 0; j < nb_.size(); ++j) s += nb_.w[j] * std::fabs(p_[j]);
    return s;
  }

  template <class Law> mps::PairwisePlasticResult step(const std::vector<double> &e, const Law &law)
  {
    const auto r = pairwise_return(law, alpha_, sum_w_ee(e), nb_.n0, D);
    for (std::size_t j = 0; j < nb_.size(); ++j) p_[j] += r.delta * (e[j] - p_[j]);
    alpha_ += r.dalpha;
    return r;
  }

  double alpha() const { return alpha_; }
  const std::vector<double> &p() const { return p_; }

 private:
  const Neighbours<D> &nb_;
  std::vector<double> p_;
  double alpha_ = 0.0;
};

// sum_j w_j e_j^2 of the trial state whose equivalent stress is q.
double sum_w_ee_of(double q, double n0, int d)
{
  const double dev = q / (cd_of(d) * 2.0 * mu);
  return dev * dev * 2.0 * n0 / ((d + 2) * d);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The neighbourhoods the other tests rely on

template <int D> void check_isotropy(unsigned seed)
{
  const auto nb = isotropic_neighbours<D>();
  std::mt19937 rng(seed);
  for (int k = 0; k < 20; ++k) {
    const Mat<D> E = sym(random_matrix<D>(rng, 1e-3));
    const auto e = extensions(nb, E);
    // theta = tr E (isotropic second moment), and (d+2)/2 (d/n0) sum w e^2 = |dev E|^2
    double sum_we = 0.0, sum_wee = 0.0, sum_eps = 0.0;
    for (std::size_t j = 0; j < nb.size(); ++j) {
      sum_we += nb.w[j] * e[j];
      sum_wee += nb.w[j] * e[j] * e[j];
      const Vec<D> En = E * nb.n[j];
      for (int a = 0; a < D; ++a) sum_eps += nb.w[j] * nb.n[j][a] * En[a];
    }
    const Mat<D> A = dev(E);
    const double expected = mps::contract(A, A);
    EXPECT_NEAR(D * sum_eps / nb.n0, mps::trace(E), 1e-15) << "d " << D << " sample " << k;
    EXPECT_NEAR(sum_we, 0.0, 1e-15 * nb.n0) << "d " << D << " sample " << k;
    EXPECT_NEAR(0.5 * (D + 2) * D / nb.n0 * sum_wee, expected, 1e-12 * expected)
        << "d " << D << " sample " << k;
  }
}

TEST(PairwisePlasticity, NeighbourhoodsHaveIsotropicMoments)
{
  EXPECT_EQ(isotropic_neighbours<2>().size(), 18u);
  EXPECT_EQ(isotropic_neighbours<3>().size(), 24u);
  check_isotropy<2>(1);
  check_isotropy<3>(2);
}

// ---------------------------------------------------------------------------------------------
// Yield

// The equivalent stress of a uniaxial stress sigma (dev eps = dev(sigma e1 e1) / 2 mu, any
// volumetric strain on top) is sigma: elastic just below the flow stress, plastic just above.
template <int D> void check_yield_onset()
{
  const auto nb = isotropic_neighbours<D>();
  const double sy0 = perfect.sy0;
  Mat<D> e1 = Mat<D>::zero();
  e1[0][0] = 1.0;
  for (double vol : {0.0, 2e-3, -5e-3}) {
    for (double sign : {1.0, -1.0}) {
      const auto strain = [&](double sigma) {
        return scaled<D>(dev(e1), sign * sigma / (2.0 * mu)) + scaled<D>(Mat<D>::identity(), vol);
      };
      for (const auto &law : {perfect, linear}) {
        BondParticle<D> below(nb), above(nb);
        // the equivalent stress is computed to ~1e-15: 1e-9 clears it
        const auto rb = below.step(extensions(nb, strain(sy0 * (1.0 - 1e-9))), law);
        EXPECT_EQ(rb.delta, 0.0) << "d " << D << " vol " << vol << " sign " << sign;
        EXPECT_EQ(rb.dalpha, 0.0);
        EXPECT_EQ(rb.sigma_y, 0.0);
        EXPECT_EQ(below.alpha(), 0.0);
        for (double p : below.p()) EXPECT_EQ(p, 0.0);
        const auto ra = above.step(extensions(nb, strain(sy0 * (1.0 + 1e-6))), law);
        EXPECT_GT(ra.dalpha, 0.0) << "d " << D << " vol " << vol << " sign " << sign;
        // dalpha = (q - sigma_y0) / (h + H) for linear hardening
        const double expected = 1e-6 * sy0 / (h_of(D) + law.H);
        EXPECT_NEAR(ra.dalpha, expected, 1e-6 * expected);
      }
    }
  }
  // pure shear tau: q = 2 tau in 2D (the uniaxial stress of the same maximum shear) and
  // sqrt(3) tau in 3D (von Mises)
  const double factor = D == 2 ? 2.0 : std::sqrt(3.0);
  for (double t : {1.0 - 1e-9, 1.0 + 1e-6}) {
    Mat<D> E = Mat<D>::zero();
    E[0][1] = E[1][0] = t * sy0 / factor / (2.0 * mu);
    BondParticle<D> particle(nb);
    const auto r = particle.step(extensions(nb, E), perfect);
    EXPECT_EQ(r.dalpha > 0.0, t > 1.0) << "d " << D << " shear at " << t << " of yield";
  }
}

TEST(PairwisePlasticity, NoFlowBelowYieldAndYieldAtTheUniaxialStress)
{
  check_yield_onset<2>();
  check_yield_onset<3>();
}

// ---------------------------------------------------------------------------------------------
// Plastic returns end on the hardening curve

template <int D, class Law> void check_on_curve(const Law &law, const std::string &name)
{
  const auto nb = isotropic_neighbours<D>();
  std::mt19937 rng(100 + D);
  std::uniform_real_distribution<double> prestrain(0.0, 0.3);
  double worst = 0.0;
  int plastic = 0;
  for (int k = 0; k < 100; ++k) {
    const double alpha_n = k % 4 == 0 ? 0.0 : prestrain(rng);
    // random strains from below yield to ~60 times the flow stress in equivalent stress
    const Mat<D> E = sym(random_matrix<D>(rng, 1e-2 * std::pow(10.0, -0.7 + 1.4 * k / 99.0)));
    const auto e = extensions(nb, E);
    BondParticle<D> particle(nb);
    const double q_trial = particle.q(e);
    double sum_trial = 0.0;
    for (std::size_t j = 0; j < nb.size(); ++j) sum_trial += nb.w[j] * e[j] * e[j];
    const auto r = pairwise_return(law, alpha_n, sum_trial, nb.n0, D);
    const double sy_n = flow_stress(law, alpha_n, 0.0);
    if (!(q_trial > sy_n)) {
      EXPECT_EQ(r.delta, 0.0) << name << " sample " << k;
      EXPECT_EQ(r.dalpha, 0.0) << name << " sample " << k;
      continue;
    }
    ++plastic;
    EXPECT_GT(r.dalpha, 0.0) << name << " sample " << k;
    EXPECT_GT(r.delta, 0.0) << name << " sample " << k;
    EXPECT_LT(r.delta, 1.0) << name << " sample " << k;
    // the reported flow stress is the law's at alpha_n + dalpha ...
    const double sy = flow_stress(law, alpha_n, r.dalpha);
    EXPECT_NEAR(r.sigma_y, sy, 1e-15 * sy) << name << " sample " << k;
    EXPECT_GE(sy, sy_n) << name << " sample " << k << ": the law softened";
    // ... and the bonds' equivalent stress after the update is that flow stress: the solver
    // stops at |q_trial - h dalpha - sigma_y| <= 1e-14 q_trial, round-off of the same order
    std::vector<double> p(nb.size());
    double sum_after = 0.0;
    for (std::size_t j = 0; j < nb.size(); ++j) {
      p[j] = r.delta * e[j];
      sum_after += nb.w[j] * (e[j] - p[j]) * (e[j] - p[j]);
    }
    const double q_after = cd_of(D) * 2.0 * mu * std::sqrt(0.5 * (D + 2) * D / nb.n0 * sum_after);
    const double err = std::fabs(q_after - sy) / sy;
    worst = std::max(worst, err);
    EXPECT_LE(std::fabs(q_after - sy), 2e-14 * q_trial)
        << name << " sample " << k << ": q " << q_after << " sigma_y " << sy;
    // the scalar equation q_trial - h dalpha = sigma_y
    EXPECT_NEAR(q_trial - h_of(D) * r.dalpha, sy, 1e-12 * q_trial) << name << " sample " << k;
  }
  EXPECT_GE(plastic, 60) << name << ": too few plastic samples";
  report(name + " d=" + std::to_string(D) + " worst |q - sigma_y| / sigma_y", worst);
}

TEST(PairwisePlasticity, ReturnLandsOnTheCurvePerfectPlasticity)
{
  check_on_curve<2>(perfect, "perfect");
  check_on_curve<3>(perfect, "perfect");
}

TEST(PairwisePlasticity, ReturnLandsOnTheCurveLinearHardening)
{
  check_on_curve<2>(linear, "linear");
  check_on_curve<3>(linear, "linear");
}

TEST(PairwisePlasticity, ReturnLandsOnTheCurveTabulated)
{
  check_on_curve<2>(TabulatedLaw{}, "tabulated");
  check_on_curve<3>(TabulatedLaw{}, "tabulated");
}

TEST(PairwisePlasticity, ReturnLandsOnTheCurveJohnsonCook)
{
  check_on_curve<2>(JohnsonCookLaw{}, "Johnson-Cook");
  check_on_curve<3>(JohnsonCookLaw{}, "Johnson-Cook");
}

// Any plastic strain alpha >= alpha_n is reached from alpha_n by the trial equivalent stress
// sigma_y(alpha) + h (alpha - alpha_n): the return must give back dalpha = alpha - alpha_n,
// within a segment of the copper curve, across its points and beyond the last one.
TEST(PairwisePlasticity, ReturnInvertsTheTabulatedCurve)
{
  const TabulatedLaw law;
  const mps::CurveHardening &curve = law.h;
  std::vector<double> starts = {0.0, 0.5 * curve.alpha[1], curve.alpha[2], 0.07};
  std::vector<double> targets;
  for (std::size_t k = 1; k < curve.alpha.size(); ++k) {
    targets.push_back(curve.alpha[k]);
    targets.push_back(0.5 * (curve.alpha[k - 1] + curve.alpha[k]));
  }
  targets.push_back(0.25);
  targets.push_back(0.6);
  int cases = 0;
  for (int d : {2, 3}) {
    const double n0 = d == 2 ? hexagonal_neighbours().n0 : icosahedral_neighbours().n0;
    for (double a_n : starts)
      for (double a : targets) {
        if (a <= a_n) continue;
        double sy, dsy;
        curve.eval(a, sy, dsy);
        const double q = sy + h_of(d) * (a - a_n);
        const auto r = pairwise_return(law, a_n, sum_w_ee_of(q, n0, d), n0, d);
        // solver residual <= 1e-14 q, i.e. dalpha to ~1e-14 (a - a_n + sigma_y / h)
        EXPECT_NEAR(r.dalpha, a - a_n, 1e-13) << "d " << d << " from " << a_n << " to " << a;
        EXPECT_NEAR(r.sigma_y, sy, 1e-9 * sy) << "d " << d << " from " << a_n << " to " << a;
        EXPECT_NEAR(r.delta, h_of(d) * (a - a_n) / q, 1e-12) << "d " << d;
        ++cases;
      }
  }
  EXPECT_GE(cases, 50);
}

// In 3D the equivalent stress is von Mises and h = 3 mu: the scalar return is J2's.
TEST(PairwisePlasticity, ThreeDimensionalReturnIsJ2RadialReturn)
{
  const double n0 = icosahedral_neighbours().n0;
  EXPECT_EQ(h_of(3), 3.0 * mu);
  const TabulatedLaw law;
  for (double alpha_n : {0.0, 0.02, 0.3})
    for (double q : {70e6, 100e6, 300e6, 1e9, 1e10}) {
      auto flow = [&law, alpha_n](double da, double &sy, double &dsy) {
        law(alpha_n, da, sy, dsy);
      };
      mps::J2Result j2{};
      double shrink;
      const bool plastic = mps::j2_radial_return(q, mu, flow, j2, shrink);
      const auto r = mps::pairwise_return(sum_w_ee_of(q, n0, 3), n0, 3, mu, flow);
      EXPECT_EQ(r.dalpha > 0.0, plastic) << "alpha_n " << alpha_n << " q " << q;
      // q rebuilt from sum w e^2 through a square root: ~1e-16 relative
      // both solvers stop at a residual <= 1e-14 q: dalpha to 1e-14 q / h each
      EXPECT_NEAR(r.dalpha, j2.dalpha, 3e-14 * q / (3.0 * mu));
      EXPECT_NEAR(r.delta, 1.0 - shrink, 1e-13) << "alpha_n " << alpha_n << " q " << q;
      EXPECT_NEAR(r.sigma_y, j2.sigma_y, 1e-12 * q) << "alpha_n " << alpha_n << " q " << q;
    }
}

// Larger trial stresses flow more: dalpha and delta grow with sum w e^2.
TEST(PairwisePlasticity, IncrementGrowsWithTheTrialStress)
{
  const double n0 = hexagonal_neighbours().n0;
  for (double alpha_n : {0.0, 0.05}) {
    double da_prev = 0.0, delta_prev = 0.0;
    for (int k = 0; k <= 200; ++k) {
      const double q = 50e6 * std::pow(1000.0, k / 200.0); // 50 MPa .. 50 GPa
      const auto r = pairwise_return(TabulatedLaw{}, alpha_n, sum_w_ee_of(q, n0, 2), n0, 2);
      EXPECT_GE(r.dalpha, da_prev) << "q " << q;
      EXPECT_GE(r.delta, delta_prev) << "q " << q;
      EXPECT_LT(r.delta, 1.0) << "q " << q;
      da_prev = r.dalpha;
      delta_prev = r.delta;
    }
    EXPECT_GT(da_prev, 0.0);
  }
  // an empty family (sum w e^2 = 0) is elastic
  const auto r = pairwise_return(TabulatedLaw{}, 0.0, 0.0, n0, 2);
  EXPECT_EQ(r.dalpha, 0.0);
  EXPECT_EQ(r.delta, 0.0);
}

// ---------------------------------------------------------------------------------------------
// The bond update

// On arbitrary (non-homogeneous) pair strains, with theta from the same pairs: the return scales
// every bond's elastic extension by 1 - delta, and sum_j w_j p_j stays zero, so the pair forces
// stay local (pairwise.h needs no S_i correction from a single particle's return).
TEST(PairwisePlasticity, ReturnIsRadialAndKeepsTheWeightedSumOfPlasticExtensionsZero)
{
  const auto nb = hexagonal_neighbours();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3e-3, 3e-3);
  BondParticle<2> particle(nb);
  const TabulatedLaw law;
  int plastic = 0;
  double worst = 0.0;
  std::vector<double> eps(nb.size());
  for (int k = 0; k < 200; ++k) {
    // drift the pair strains randomly
    double sum = 0.0;
    for (std::size_t j = 0; j < nb.size(); ++j) {
      eps[j] += u(rng);
      sum += nb.w[j] * eps[j];
    }
    std::vector<double> e(nb.size());
    const double theta = 2.0 * sum / nb.n0;
    for (std::size_t j = 0; j < nb.size(); ++j) e[j] = eps[j] - theta / 2.0;
    std::vector<double> trial(nb.size());
    for (std::size_t j = 0; j < nb.size(); ++j) trial[j] = e[j] - particle.p()[j];
    const double alpha_n = particle.alpha();
    const auto r = particle.step(e, law);
    EXPECT_GE(particle.alpha(), alpha_n);
    if (r.dalpha > 0.0) ++plastic;
    // after = e - p is a difference: round-off ~1e-16 of the largest of e, p
    double scale = 0.0;
    for (std::size_t j = 0; j < nb.size(); ++j)
      scale = std::max({scale, std::fabs(e[j]), std::fabs(particle.p()[j])});
    for (std::size_t j = 0; j < nb.size(); ++j) {
      const double after = e[j] - particle.p()[j];
      EXPECT_NEAR(after, (1.0 - r.delta) * trial[j], 1e-14 * scale) << "step " << k;
    }
    const double rel = std::fabs(particle.sum_w_p()) / particle.sum_w_abs_p();
    if (particle.sum_w_abs_p() > 0.0) worst = std::max(worst, rel);
  }
  report("worst |sum w p| / sum w |p|", worst);
  EXPECT_GT(plastic, 50);
  EXPECT_LE(worst, 1e-13);
}

// ---------------------------------------------------------------------------------------------
// A load, unload, reload and reverse cycle along the isochoric uniaxial strain s U (equivalent
// strain s): elastic q = h s up to yield, then q = sigma_y(alpha) and s = alpha + q / h;
// elastic unloading with the initial slope h; the bonds' plastic strain equals alpha; reloading
// yields again at the flow stress reached; reversed, the particle yields at -sigma_y(alpha).

template <int D> void check_cycle()
{
  const auto nb = isotropic_neighbours<D>();
  const TabulatedLaw law;
  const double h = h_of(D), ds = 1e-4, s_max = 0.2, sy0 = law.h.sigma[0];
  const Mat<D> U = uniaxial_direction<D>();
  const auto e_of = [&](double s) { return extensions(nb, scaled<D>(U, s)); };
  BondParticle<D> particle(nb);
  const std::string tag = "d=" + std::to_string(D);

  // (i) loading
  double alpha_prev = 0.0, initial_slope = 0.0, s_yield = 0.0;
  const int n_load = static_cast<int>(std::lround(s_max / ds));
  for (int k = 1; k <= n_load; ++k) {
    const double s = k * ds;
    const auto e = e_of(s);
    const auto r = particle.step(e, law);
    const double q = particle.q(e);
    ASSERT_GE(particle.alpha(), alpha_prev) << tag << " s " << s;
    alpha_prev = particle.alpha();
    if (r.dalpha == 0.0) {
      // the elastic line; q ~ 1e8, round-off ~1e-15 relative
      EXPECT_NEAR(q, h * s, 1e-12 * h * s) << tag << " s " << s;
      EXPECT_LE(q, sy0) << tag << " s " << s;
      if (k == 1) initial_slope = q / s;
      continue;
    }
    if (s_yield == 0.0) s_yield = s;
    // the bonds' elastic extensions (~1e-3) are differences of extensions and plastic
    // extensions up to ~0.2: round-off ~1e-14 relative in q
    double sy, dsy;
    law.h.eval(particle.alpha(), sy, dsy);
    EXPECT_NEAR(q, sy, 1e-11 * sy) << tag << " s " << s;
    EXPECT_NEAR(s, particle.alpha() + q / h, 1e-12 * s) << tag << " s " << s;
  }
  ASSERT_GT(initial_slope, 0.0);
  EXPECT_NEAR(initial_slope, h, 1e-12 * h);
  EXPECT_GT(s_yield, sy0 / h);
  EXPECT_LE(s_yield, sy0 / h + ds);
  const double alpha_max = particle.alpha();
  const double q_max = particle.q(e_of(s_max));
  report(tag + " plastic strain at s = 0.2", alpha_max);
  report(tag + " flow stress at s = 0.2", q_max);
  EXPECT_GT(alpha_max, 0.19);

  // (ii) unloading to zero stress: elastic, slope h
  const int n_unload = static_cast<int>((s_max - alpha_max) / ds);
  double q_prev = q_max;
  for (int k = 1; k <= n_unload; ++k) {
    const double s = s_max - k * ds;
    const auto e = e_of(s);
    const auto r = particle.step(e, law);
    EXPECT_EQ(r.dalpha, 0.0) << tag << " unloading s " << s;
    EXPECT_EQ(r.delta, 0.0) << tag << " unloading s " << s;
    const double q = particle.q(e);
    // a difference of two stresses ~2.5e8 over h ds ~1e7: round-off ~1e-14 relative
    EXPECT_NEAR((q_prev - q) / ds, initial_slope, 1e-9 * initial_slope) << tag << " s " << s;
    q_prev = q;
  }
  EXPECT_EQ(particle.alpha(), alpha_max);
  // the stress vanishes at s = alpha (the residual strain is the plastic strain), and the
  // bonds' plastic extensions are the plastic strain tensor alpha U
  EXPECT_LE(particle.q(e_of(alpha_max)), 1e-9 * q_max) << tag;
  EXPECT_NEAR(particle.plastic_strain(), alpha_max, 1e-12 * alpha_max) << tag;
  const auto p_expected = e_of(alpha_max);
  for (std::size_t j = 0; j < nb.size(); ++j)
    EXPECT_NEAR(particle.p()[j], p_expected[j], 1e-12 * alpha_max) << tag << " bond " << j;

  // (iii) reloading: elastic up to the flow stress reached, plastic beyond it
  {
    BondParticle<D> copy = particle;
    const auto r = copy.step(e_of(s_max * (1.0 - 1e-9)), law);
    EXPECT_EQ(r.dalpha, 0.0) << tag << " reloading below the previous maximum";
  }
  {
    BondParticle<D> copy = particle;
    const auto r = copy.step(e_of(s_max + ds), law);
    EXPECT_GT(r.dalpha, 0.0) << tag << " reloading beyond the previous maximum";
    double sy, dsy;
    law.h.eval(copy.alpha(), sy, dsy);
    EXPECT_NEAR(copy.q(e_of(s_max + ds)), sy, 1e-11 * sy);
  }

  // (iv) reverse loading from the unloaded state: elastic until |q| = sigma_y(alpha_max)
  const double s_reverse = alpha_max - q_max / h;
  double s = alpha_max;
  double s_first_plastic = 0.0;
  alpha_prev = particle.alpha();
  for (int k = 1; k <= 100000 && s > s_reverse - 0.05; ++k) {
    s = alpha_max - k * ds;
    const auto e = e_of(s);
    const auto r = particle.step(e, law);
    ASSERT_GE(particle.alpha(), alpha_prev) << tag << " s " << s;
    alpha_prev = particle.alpha();
    if (r.dalpha > 0.0 && s_first_plastic == 0.0) s_first_plastic = s;
    if (r.dalpha == 0.0) {
      EXPECT_NEAR(particle.q(e), h * (alpha_max - s), 1e-9 * q_max) << tag << " s " << s;
    } else {
      double sy, dsy;
      law.h.eval(particle.alpha(), sy, dsy);
      EXPECT_NEAR(particle.q(e), sy, 1e-11 * sy) << tag << " s " << s;
    }
  }
  report(tag + " reverse yield at s", s_first_plastic);
  EXPECT_LT(s_first_plastic, s_reverse);
  EXPECT_GE(s_first_plastic, s_reverse - ds);
  EXPECT_GT(particle.alpha(), alpha_max);
}

TEST(PairwisePlasticity, LoadUnloadReloadReverseCycle2D)
{
  check_cycle<2>();
}

TEST(PairwisePlasticity, LoadUnloadReloadReverseCycle3D)
{
  check_cycle<3>();
}

// The energy and the return depend on squares of the extensions: the same path in compression
// gives the same plastic strain and stress history, bond extensions of opposite sign.
template <int D> void check_symmetry()
{
  const auto nb = isotropic_neighbours<D>();
  const TabulatedLaw law;
  const Mat<D> U = uniaxial_direction<D>();
  BondParticle<D> tension(nb), compression(nb);
  int plastic = 0;
  for (int k = 1; k <= 300; ++k) {
    const double s = 2e-4 * k * (k < 200 ? 1.0 : 0.5); // loading, then a partial unloading
    const auto et = extensions(nb, scaled<D>(U, s));
    const auto ec = extensions(nb, scaled<D>(U, -s));
    const auto rt = tension.step(et, law);
    const auto rc = compression.step(ec, law);
    if (rt.dalpha > 0.0) ++plastic;
    EXPECT_EQ(rt.dalpha, rc.dalpha) << "d " << D << " step " << k;
    EXPECT_EQ(rt.delta, rc.delta) << "d " << D << " step " << k;
    EXPECT_EQ(tension.q(et), compression.q(ec)) << "d " << D << " step " << k;
    for (std::size_t j = 0; j < nb.size(); ++j)
      EXPECT_EQ(tension.p()[j], -compression.p()[j]) << "d " << D << " step " << k;
  }
  EXPECT_GT(plastic, 100);
}

TEST(PairwisePlasticity, TensionAndCompressionAreSymmetric)
{
  check_symmetry<2>();
  check_symmetry<3>();
}

// Along a proportional path the end state satisfies s = alpha + sigma_y(alpha) / h whatever the
// steps: one step from s = 0.01 to 0.05 (across curve points) against 100.
template <int D> void check_step_size()
{
  const auto nb = isotropic_neighbours<D>();
  const TabulatedLaw law;
  const Mat<D> U = uniaxial_direction<D>();
  BondParticle<D> initial(nb);
  for (int k = 1; k <= 100; ++k) initial.step(extensions(nb, scaled<D>(U, 1e-4 * k)), law);
  ASSERT_GT(initial.alpha(), 0.0);
  BondParticle<D> one = initial, many = initial;
  const auto e_end = extensions(nb, scaled<D>(U, 0.05));
  one.step(e_end, law);
  for (int k = 1; k <= 100; ++k)
    many.step(extensions(nb, scaled<D>(U, 0.01 + 0.04 * k / 100.0)), law);
  const std::string tag = "d=" + std::to_string(D);
  report(tag + " alpha 1 step", one.alpha());
  report(tag + " alpha 100 steps", many.alpha());
  EXPECT_NEAR(one.alpha(), many.alpha(), 1e-10 * many.alpha()) << tag;
  EXPECT_NEAR(one.q(e_end), many.q(e_end), 1e-10 * many.q(e_end)) << tag;
  EXPECT_NEAR(one.plastic_strain(), many.plastic_strain(), 1e-10 * many.alpha()) << tag;
  // and the state is on the curve at the plastic strain the curve gives for s = 0.05
  double sy, dsy;
  law.h.eval(one.alpha(), sy, dsy);
  EXPECT_NEAR(0.05, one.alpha() + sy / h_of(D), 1e-12) << tag;
}

TEST(PairwisePlasticity, ProportionalLoadingIsStepSizeIndependent)
{
  check_step_size<2>();
  check_step_size<3>();
}
