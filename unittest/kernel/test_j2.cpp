// Finite-strain J2 return mapping of j2.h (copper constants): elastic steps reduce to the
// neo-Hookean law of hyperelastic.h, plastic steps end on the yield surface, plastic flow is
// isochoric, the update is frame-indifferent, step-size (in)dependence under proportional
// loading, a homogeneous uniaxial-stress load-unload cycle against the multilinear copper curve,
// and rejection of det F <= 0.
#include "lattice.h"

#include "kernel/material/hardening.h"
#include "kernel/material/hyperelastic.h"
#include "kernel/material/j2.h"
#include "kernel/material/material_file.h"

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
const double bulk = youngs / (3.0 * (1.0 - 2.0 * poisson));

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

struct TabulatedLaw {
  mps::CurveHardening h;
  void operator()(double alpha_n, double da, double &sy, double &dsy) const
  {
    h.eval(alpha_n + da, sy, dsy);
  }
};

struct JohnsonCookLaw {
  mps::JohnsonCookHardening h;
  double dt, T;
  void operator()(double alpha_n, double da, double &sy, double &dsy) const
  {
    h.increment(alpha_n, dt, T)(da, sy, dsy);
  }
};

const LinearLaw perfect{75e6, 0.0};
const LinearLaw linear{75e6, 1e9};

std::vector<mps::CurvePoint> copper_curve()
{
  return {{75e6 / youngs, 75e6}, {0.01, 120e6}, {0.05, 180e6}, {0.10, 220e6}, {0.20, 250e6}};
}

TabulatedLaw tabulated()
{
  return {mps::CurveHardening(copper_curve(), youngs)};
}

// OFHC copper Johnson-Cook constants, strain rate 1e3-1e4 /s (dt = 1e-6 s), 400 K.
JohnsonCookLaw johnson_cook()
{
  JohnsonCookLaw law;
  law.h.p = {90e6, 292e6, 0.31, 0.025, 1.09, 1.0};
  law.h.T_ref = 298.0;
  law.h.T_melt = 1356.0;
  law.dt = 1e-6;
  law.T = 400.0;
  return law;
}

template <class Law> double flow_stress(const Law &law, double alpha_n, double da)
{
  double sy, dsy;
  law(alpha_n, da, sy, dsy);
  return sy;
}

// One j2_update with the law's flow function frozen at the state's alpha_n.
template <class Law>
bool step(const Mat<3> &F, const Law &law, mps::J2State &state, mps::J2Result &out)
{
  const double alpha_n = state.alpha;
  auto flow = [&law, alpha_n](double da, double &sy, double &dsy) { law(alpha_n, da, sy, dsy); };
  return mps::j2_update(F, bulk, mu, flow, state, out);
}

// von Mises stress sqrt(3/2) |dev tau|.
double von_mises(const Mat<3> &tau)
{
  const Mat<3> s = dev(tau);
  return std::sqrt(1.5 * mps::contract(s, s));
}

Mat<3> diag(double a, double b, double c)
{
  Mat<3> F = Mat<3>::zero();
  F[0][0] = a;
  F[1][1] = b;
  F[2][2] = c;
  return F;
}

// Isochoric uniaxial stretch diag(l, l^-1/2, l^-1/2).
Mat<3> isochoric_stretch(double l)
{
  return diag(l, 1.0 / std::sqrt(l), 1.0 / std::sqrt(l));
}

// Random F = I + scale * R with det F >= 0.5.
Mat<3> random_deformation(std::mt19937 &rng, double scale)
{
  for (;;) {
    const Mat<3> F = Mat<3>::identity() + random_matrix<3>(rng, scale);
    if (mps::determinant(F) >= 0.5) return F;
  }
}

// A plastically deformed state: a few random plastic steps from the virgin state.
template <class Law> mps::J2State prestrained(const Law &law, std::mt19937 &rng)
{
  mps::J2State state;
  mps::J2Result out;
  Mat<3> F = Mat<3>::identity();
  for (int k = 0; k < 5; ++k) {
    F = random_deformation(rng, 0.02) * F;
    step(F, law, state, out);
  }
  return state;
}

double relative(double a, double b)
{
  return std::fabs(a - b) / std::fabs(b);
}
double relative(const Mat<3> &A, const Mat<3> &B)
{
  return max_abs(A - B) / max_abs(B);
}

// Loads along the isochoric uniaxial stretch from l0 to l1 in n equal log-strain increments.
template <class Law>
mps::J2Result stretch_path(const Law &law, mps::J2State &state, double l0, double l1, int n)
{
  mps::J2Result out{};
  for (int k = 1; k <= n; ++k) {
    const double l = l0 * std::pow(l1 / l0, static_cast<double>(k) / n);
    EXPECT_TRUE(step(isochoric_stretch(l), law, state, out));
  }
  return out;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// (a) elastic steps

TEST(J2, ElasticStepIsHencky)
{
  // elastic steps leave the state alone and give tau = K ln J I + 2 mu dev(ln V)
  std::mt19937 rng(21);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Mat<3> F = random_deformation(rng, 2e-4);
    mps::J2State state;
    mps::J2Result out;
    ASSERT_TRUE(step(F, linear, state, out));
    EXPECT_EQ(out.dalpha, 0.0);
    EXPECT_EQ(out.sigma_y, 0.0);
    EXPECT_EQ(state.alpha, 0.0);
    EXPECT_EQ(max_abs(state.cp_inv - Mat<3>::identity()), 0.0) << "elastic step moved Cp^-1";
    // reference: log strain of b = F F^T from its own eigen-decomposition
    double lam2[3];
    Mat<3> V;
    mps::symmetric_eigen(F * mps::transpose(F), lam2, V);
    double e[3], t[3];
    for (int a = 0; a < 3; ++a) e[a] = 0.5 * std::log(lam2[a]);
    const double lnJ = e[0] + e[1] + e[2];
    double W = 0.5 * bulk * lnJ * lnJ;
    for (int a = 0; a < 3; ++a) {
      t[a] = bulk * lnJ + 2.0 * mu * (e[a] - lnJ / 3.0);
      W += mu * (e[a] - lnJ / 3.0) * (e[a] - lnJ / 3.0);
    }
    const Mat<3> tau = mps::spectral_compose(V, t);
    ASSERT_LT(von_mises(tau), linear.sy0) << "sample " << k << " is not elastic";
    const double err = max_abs(out.tau - tau) / mu;
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-14) << "sample " << k;
    EXPECT_NEAR(out.energy, W, 1e-15 * mu) << "sample " << k;
    // and at small strain it is linear elasticity, like the neo-Hookean law
    Mat<3> tau_nh;
    double W_nh;
    ASSERT_TRUE(mps::neo_hookean<3>(F, bulk, mu, tau_nh, W_nh));
    EXPECT_LE(max_abs(out.tau - tau_nh), 1e-3 * max_abs(tau_nh)) << "sample " << k;
  }
  report("elastic step worst |tau - tau_hencky| / mu", worst);
}

// ---------------------------------------------------------------------------------------------
// (b) plastic steps end on the yield surface

template <class Law>
void check_on_yield_surface(const Law &law, const std::string &name, unsigned seed)
{
  std::mt19937 rng(seed);
  double worst = 0.0;
  int plastic = 0;
  for (int k = 0; k < 40; ++k) {
    mps::J2State state = k % 2 ? prestrained(law, rng) : mps::J2State{};
    const double alpha_n = state.alpha;
    const Mat<3> F = random_deformation(rng, 0.02);
    mps::J2Result out;
    ASSERT_TRUE(step(F, law, state, out));
    if (out.dalpha == 0.0) continue;
    ++plastic;
    const double sy = flow_stress(law, alpha_n, out.dalpha);
    const double err = relative(von_mises(out.tau), sy);
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-10) << name << " sample " << k << ": q " << von_mises(out.tau) << " sigma_y "
                          << sy;
    EXPECT_NEAR(out.sigma_y, sy, 1e-14 * sy) << name << " sample " << k;
    EXPECT_NEAR(state.alpha, alpha_n + out.dalpha, 1e-15) << name << " sample " << k;
  }
  EXPECT_GE(plastic, 35) << name << ": too few plastic samples";
  report(name + " worst relative distance to the yield surface", worst);
}

TEST(J2, PlasticStepEndsOnYieldSurfacePerfectPlasticity)
{
  check_on_yield_surface(perfect, "perfect plasticity", 31);
}

TEST(J2, PlasticStepEndsOnYieldSurfaceLinearHardening)
{
  check_on_yield_surface(linear, "linear hardening", 32);
}

TEST(J2, PlasticStepEndsOnYieldSurfaceJohnsonCook)
{
  check_on_yield_surface(johnson_cook(), "Johnson-Cook", 33);
}

TEST(J2, PlasticStepEndsOnYieldSurfaceTabulated)
{
  check_on_yield_surface(tabulated(), "tabulated", 34);
}

// ---------------------------------------------------------------------------------------------
// (c) isochoric plastic flow

TEST(J2, PlasticFlowIsIsochoric)
{
  std::mt19937 rng(41);
  const auto law = tabulated();
  mps::J2State state;
  mps::J2Result out;
  Mat<3> F = Mat<3>::identity();
  int plastic = 0;
  double worst = 0.0, asym = 0.0;
  for (int k = 0; k < 2000; ++k) {
    // random increments (stretch and spin); reject those that would invert the particle
    Mat<3> Fn = random_deformation(rng, 0.005) * F;
    if (mps::determinant(Fn) < 0.5 || mps::determinant(Fn) > 2.0) continue;
    F = Fn;
    ASSERT_TRUE(step(F, law, state, out));
    if (out.dalpha > 0.0) ++plastic;
    const double err = std::fabs(mps::determinant(state.cp_inv) - 1.0);
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-12) << "step " << k;
    asym = std::max(asym,
                    max_abs(state.cp_inv - mps::transpose(state.cp_inv)) / max_abs(state.cp_inv));
  }
  report("plastic steps", plastic);
  report("final alpha", state.alpha);
  report("worst |det Cp^-1 - 1|", worst);
  report("worst asymmetry of Cp^-1", asym);
  EXPECT_GE(plastic, 500);
  EXPECT_LE(asym, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// (d) frame indifference

template <class Law>
void check_frame_indifference(const Law &law, const std::string &name, unsigned seed)
{
  std::mt19937 rng(seed);
  double worst_tau = 0.0, worst_alpha = 0.0;
  for (int k = 0; k < 20; ++k) {
    const mps::J2State initial = prestrained(law, rng);
    const Mat<3> F = random_deformation(rng, 0.03) * random_deformation(rng, 0.03);
    const Mat<3> Q = random_rotation<3>(rng);
    mps::J2State s1 = initial, s2 = initial;
    mps::J2Result r1, r2;
    ASSERT_TRUE(step(F, law, s1, r1));
    ASSERT_TRUE(step(Q * F, law, s2, r2));
    ASSERT_GT(r1.dalpha, 0.0) << "sample " << k << " is not plastic";
    const double e_tau = relative(r2.tau, Q * r1.tau * mps::transpose(Q));
    const double e_alpha = relative(s2.alpha, s1.alpha);
    worst_tau = std::max(worst_tau, e_tau);
    worst_alpha = std::max(worst_alpha, e_alpha);
    EXPECT_LE(e_tau, 1e-10) << name << " sample " << k;
    EXPECT_LE(e_alpha, 1e-10) << name << " sample " << k;
    EXPECT_LE(relative(s2.cp_inv, s1.cp_inv), 1e-10) << name << " sample " << k;
    EXPECT_NEAR(r2.energy, r1.energy, 1e-10 * r1.energy) << name << " sample " << k;
  }
  report(name + " worst tau difference", worst_tau);
  report(name + " worst alpha difference", worst_alpha);
}

TEST(J2, FrameIndifference)
{
  check_frame_indifference(linear, "linear hardening", 51);
  check_frame_indifference(johnson_cook(), "Johnson-Cook", 52);
}

// ---------------------------------------------------------------------------------------------
// (e) step-size independence under proportional loading: isochoric uniaxial stretch from
// log strain 0.01 (already plastic, reached in 100 steps) to 0.05, in 1 step vs 100 steps.

namespace {

struct StepSizeComparison {
  double alpha_1, alpha_100, tau_1, tau_100, d_alpha, d_tau;
};

template <class Law> StepSizeComparison compare_step_sizes(const Law &law)
{
  const double l0 = std::exp(0.01), l1 = std::exp(0.05);
  mps::J2State initial;
  stretch_path(law, initial, 1.0, l0, 100);
  mps::J2State one = initial, many = initial;
  const mps::J2Result r1 = stretch_path(law, one, l0, l1, 1);
  const mps::J2Result r100 = stretch_path(law, many, l0, l1, 100);
  return {one.alpha,
          many.alpha,
          r1.tau[0][0],
          r100.tau[0][0],
          relative(one.alpha, many.alpha),
          relative(r1.tau, r100.tau)};
}

void report_comparison(const std::string &name, const StepSizeComparison &c)
{
  report(name + " alpha 1 step", c.alpha_1);
  report(name + " alpha 100 steps", c.alpha_100);
  report(name + " tau_xx 1 step", c.tau_1);
  report(name + " tau_xx 100 steps", c.tau_100);
  report(name + " relative difference alpha", c.d_alpha);
  report(name + " relative difference tau", c.d_tau);
}

} // namespace

// With perfect plasticity the end state of a proportional path is on the yield surface in the
// fixed direction diag(2, -1, -1) with J = 1, whatever the step size: tau must agree.
TEST(J2, ProportionalLoadingStressIsStepSizeIndependentPerfectPlasticity)
{
  const StepSizeComparison c = compare_step_sizes(perfect);
  report_comparison("perfect plasticity", c);
  EXPECT_LE(c.d_tau, 1e-10);
}

// Exact radial return (e.g. the exponential-map / logarithmic-strain return of Simo 1992)
// reproduces a proportional path in one step. This asserts that property for linear hardening.
TEST(J2, ProportionalLoadingIsStepSizeIndependentLinearHardening)
{
  const StepSizeComparison c = compare_step_sizes(linear);
  report_comparison("linear hardening", c);
  EXPECT_LE(c.d_alpha, 1e-6) << "one step vs 100 steps: alpha " << c.alpha_1 << " vs "
                             << c.alpha_100;
  EXPECT_LE(c.d_tau, 1e-6) << "one step vs 100 steps: tau_xx " << c.tau_1 << " vs " << c.tau_100;
}

namespace {

struct UniaxialPoint {
  double eps, sigma, dalpha;
};

// Drives F = diag(exp(eps), l, l) with the lateral stretch l solved (secant) for zero lateral
// Cauchy stress; the J2 state is committed only once the lateral solve has converged.
class UniaxialStress {
 public:
  explicit UniaxialStress(const TabulatedLaw &law) : law_(law) {}

  // Advances to axial log strain eps; false if the lateral solve fails.
  bool advance(double eps, UniaxialPoint &p)
  {
    const double de = eps - eps_;
    double x0 = lateral_ * std::exp(-poisson * de); // elastic guess
    double x1 = lateral_ * std::exp(-0.5 * de);     // plastic (isochoric) guess
    if (x1 == x0) x1 = x0 * (1.0 + 1e-9);
    Trial t0 = trial(eps, x0), t1 = trial(eps, x1);
    // Hencky elasticity makes the elastic guess exact: lateral log strain -nu eps
    if (converged(t0) && !converged(t1)) {
      std::swap(t0, t1);
      std::swap(x0, x1);
    }
    for (int it = 0; it < 100; ++it) {
      if (converged(t1)) {
        state_ = t1.state;
        lateral_ = x1;
        eps_ = eps;
        p = {eps, t1.sigma_xx, t1.out.dalpha};
        worst_residual_ = std::max(worst_residual_, std::fabs(t1.sigma_yy / t1.sigma_xx));
        iterations_ += it;
        return true;
      }
      if (converged(t0) || t1.sigma_yy == t0.sigma_yy) break;
      const double x2 = x1 - t1.sigma_yy * (x1 - x0) / (t1.sigma_yy - t0.sigma_yy);
      x0 = x1;
      t0 = t1;
      x1 = x2;
      t1 = trial(eps, x1);
    }
    return false;
  }

  double worst_lateral_residual() const { return worst_residual_; }
  long iterations() const { return iterations_; }

 private:
  struct Trial {
    mps::J2State state;
    mps::J2Result out;
    double sigma_xx, sigma_yy;
  };

  Trial trial(double eps, double lateral) const
  {
    Trial t{state_, {}, 0.0, 0.0};
    const Mat<3> F = diag(std::exp(eps), lateral, lateral);
    const double J = mps::determinant(F);
    if (!step(F, law_, t.state, t.out)) return t;
    t.sigma_xx = t.out.tau[0][0] / J;
    t.sigma_yy = t.out.tau[1][1] / J;
    return t;
  }

  // |sigma_yy| <= 1e-6 |sigma_xx|, with a 1e-3 Pa floor (round-off of tau is ~1e-5 Pa).
  static bool converged(const Trial &t)
  {
    return std::fabs(t.sigma_yy) <= std::max(1e-6 * std::fabs(t.sigma_xx), 1e-3);
  }

  const TabulatedLaw &law_;
  mps::J2State state_;
  double lateral_ = 1.0, eps_ = 0.0;
  double worst_residual_ = 0.0;
  long iterations_ = 0;
};

} // namespace

TEST(J2, UniaxialStressCycleFollowsTheCurve)
{
  const auto curve = copper_curve();
  const TabulatedLaw law = tabulated();
  const double de = 1e-4, eps_max = 0.2;

  // loading strains: k de, with the curve's strains put in exactly
  std::vector<double> load;
  for (int k = 1; k * de < eps_max + 0.5 * de; ++k) load.push_back(k * de);
  for (const auto &p : curve) {
    auto it = std::lower_bound(load.begin(), load.end(), p.strain - 1e-9);
    if (it != load.end() && std::fabs(*it - p.strain) < 1e-9)
      *it = p.strain;
    else
      load.insert(it, p.strain);
  }
  ASSERT_EQ(load.back(), eps_max);

  UniaxialStress driver(law);
  std::vector<UniaxialPoint> loading, unloading;
  for (double eps : load) {
    UniaxialPoint p;
    ASSERT_TRUE(driver.advance(eps, p)) << "lateral solve failed at eps " << eps;
    loading.push_back(p);
  }
  const UniaxialPoint top = loading.back();
  for (int k = 1; k < 1000; ++k) {
    UniaxialPoint p;
    ASSERT_TRUE(driver.advance(eps_max - k * de, p)) << "lateral solve failed in unloading";
    unloading.push_back(p);
    if (p.sigma <= 0.0) break;
  }
  ASSERT_GE(unloading.size(), 2u);
  ASSERT_LE(unloading.back().sigma, 0.0) << "never reached zero stress";
  report("lateral solve worst |sigma_yy / sigma_xx|", driver.worst_lateral_residual());
  report("lateral solve secant iterations per step",
         double(driver.iterations()) / (loading.size() + unloading.size()));

  // (i) the computed stress at each curve point's strain
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const auto it = std::find_if(loading.begin(), loading.end(),
                                 [&](const UniaxialPoint &p) { return p.eps == curve[k].strain; });
    ASSERT_NE(it, loading.end());
    const double err = relative(it->sigma, curve[k].stress);
    report("sigma at eps " + std::to_string(curve[k].strain), it->sigma);
    report("relative error at curve point " + std::to_string(k), err);
    EXPECT_LE(err, 0.01) << "curve point " << k << " (" << curve[k].strain << ", "
                         << curve[k].stress << "): computed " << it->sigma;
  }

  // (ii) unloading slope over the first de of unloading
  for (const auto &p : unloading) EXPECT_EQ(p.dalpha, 0.0) << "plastic step in unloading";
  const double slope = (top.sigma - unloading.front().sigma) / (top.eps - unloading.front().eps);
  report("sigma_max", top.sigma);
  report("unloading slope", slope);
  report("unloading slope relative error", relative(slope, youngs));
  EXPECT_LE(relative(slope, youngs), 0.01);

  // (iii) residual strain at zero stress (linear interpolation over the last increment)
  const UniaxialPoint &a = unloading[unloading.size() - 2], &b = unloading.back();
  const double residual = a.eps - a.sigma * (a.eps - b.eps) / (a.sigma - b.sigma);
  const double expected = top.eps - top.sigma / youngs;
  report("residual strain", residual);
  report("expected residual strain eps_max - sigma_max/E", expected);
  report("residual strain relative error", relative(residual, expected));
  EXPECT_LE(relative(residual, expected), 0.02);
}

// ---------------------------------------------------------------------------------------------
// (g) inverted particles

TEST(J2, RejectsNonPositiveDeterminant)
{
  std::mt19937 rng(71);
  const mps::J2State initial = prestrained(linear, rng);
  ASSERT_GT(initial.alpha, 0.0);
  Mat<3> singular = Mat<3>::identity();
  singular[2][2] = 0.0;
  singular[0][2] = 0.5;
  const Mat<3> reflection = diag(-1.0, 1.0, 1.0);
  for (const Mat<3> &F :
       {singular, reflection, 1.1 * reflection, -1.0 * Mat<3>::identity(), Mat<3>::zero()}) {
    ASSERT_LE(mps::determinant(F), 0.0);
    mps::J2State state = initial;
    mps::J2Result out{};
    out.dalpha = 42.0;
    EXPECT_FALSE(step(F, linear, state, out));
    EXPECT_EQ(state.alpha, initial.alpha) << "state must be left untouched";
    EXPECT_EQ(max_abs(state.cp_inv - initial.cp_inv), 0.0) << "state must be left untouched";
    EXPECT_EQ(out.dalpha, 42.0) << "result must be left untouched";
  }
}

// ---------------------------------------------------------------------------------------------
// The series route (be within 10 % of the identity) and the spectral one give the same step.

TEST(J2, SeriesAndSpectralReturnsAgree)
{
  std::mt19937 rng(83);
  const auto law = johnson_cook();
  int plastic = 0, elastic = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // odd trials: a virgin particle strained below yield (elastic); even: a plastically
    // prestrained one strained further (mostly plastic). A rotation on top, and be within the
    // series' radius.
    const bool small = trial % 2 == 1;
    const mps::J2State start = small ? mps::J2State{} : prestrained(law, rng);
    const Mat<3> F = random_rotation<3>(rng) *
                     random_deformation(rng, small ? 3e-4 : 0.004 * (1 + trial % 8));
    const Mat<3> be = F * start.cp_inv * mps::transpose(F);
    mps::Sym L;
    if (!mps::log_near_identity(mps::sym_of(be), L)) continue;
    for (double &e : L.s) e *= 0.5;
    const double alpha_n = start.alpha;
    auto flow = [&law, alpha_n](double da, double &sy, double &dsy) { law(alpha_n, da, sy, dsy); };
    mps::J2State s1 = start, s2 = start;
    mps::J2Result r1{}, r2{};
    ASSERT_TRUE(mps::j2_return_series(F, L, bulk, mu, flow, s1, r1));
    ASSERT_TRUE(mps::j2_return_spectral(F, be, bulk, mu, flow, s2, r2));
    EXPECT_LT(max_abs(r1.tau - r2.tau), 1e-12 * max_abs(r2.tau) + 1e-3);
    EXPECT_LT(max_abs(s1.cp_inv - s2.cp_inv), 1e-13);
    EXPECT_NEAR(r1.dalpha, r2.dalpha, 1e-15);
    EXPECT_NEAR(r1.energy, r2.energy, 1e-12 * r2.energy + 1e-6);
    (r2.dalpha > 0.0 ? plastic : elastic)++;
  }
  // both branches of the return were compared
  EXPECT_GT(plastic, 50);
  EXPECT_GT(elastic, 50);
}

TEST(J2, SeriesRangeAndFallback)
{
  // ln and exp against their scalar values on diagonal matrices, at the edge of the range
  const mps::Sym b = {{1.0 + 0.055, 1.0 - 0.055, 1.0 + 0.03, 0.0, 0.0, 0.0}}; // ||b - I|| 0.083
  mps::Sym L, E;
  ASSERT_TRUE(mps::log_near_identity(b, L));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(L.s[a], std::log(b.s[a]), 1e-16);
  ASSERT_TRUE(mps::exp_near_zero(L, E));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(E.s[a], b.s[a], 2e-16);
  // a rotated one: exp(ln b) = b off the diagonal too
  std::mt19937 rng(5);
  const Mat<3> Q = random_rotation<3>(rng);
  const mps::Sym br = mps::sym_of(Q * mps::mat_of(b) * mps::transpose(Q));
  ASSERT_TRUE(mps::log_near_identity(br, L));
  ASSERT_TRUE(mps::exp_near_zero(L, E));
  EXPECT_LT(max_abs(mps::mat_of(E) - mps::mat_of(br)), 1e-15);
  // outside the range the series refuse, and j2_update takes the spectral route: an elastic
  // volumetric compression of 20 % gives the Hencky pressure K ln J exactly
  EXPECT_FALSE(mps::log_near_identity({{0.8, 0.8, 0.8, 0.0, 0.0, 0.0}}, L));
  EXPECT_FALSE(mps::exp_near_zero({{0.2, -0.1, 0.0, 0.0, 0.0, 0.0}}, E));
  mps::J2State state;
  mps::J2Result out{};
  const double s = std::cbrt(0.8);
  ASSERT_TRUE(step(diag(s, s, s), perfect, state, out));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(out.tau[a][a], bulk * std::log(0.8), 1e-6 * bulk);
}

// The Newton iteration started from a guess (the particle's last increment) ends at the same
// increment as from the elastic predictor, and a guess at the solution saves most evaluations:
// Johnson-Cook copper at 2000 1/s, whose rate term makes the predictor's start poor.
TEST(J2, WarmStartConvergesToTheSameIncrementInFewerEvaluations)
{
  mps::JohnsonCookHardening jc;
  jc.p.A = 90e6;
  jc.p.B = 292e6;
  jc.p.n = 0.31;
  jc.p.C = 0.025;
  jc.p.m = 1.09;
  jc.p.rate0 = 1.0;
  jc.T_ref = 298;
  jc.T_melt = 1356;
  const double h = 3.0 * mu, dt = 2e-8;
  for (const double alpha_n : {0.0005, 0.003, 0.3}) {
    const auto law = jc.increment(alpha_n, dt, 320.0);
    int calls = 0;
    auto flow = [&](double da, double &sy, double &dsy) {
      calls++;
      law(da, sy, dsy);
    };
    const double expect = 4e-5; // 2000 1/s over dt
    double sy, dsy, sy0, dsy0;
    law(expect, sy, dsy);
    const double q = sy + h * expect; // the trial stress that yields by exactly `expect`
    law(0.0, sy0, dsy0);
    calls = 0;
    const double cold = mps::j2_plastic_increment(q, h, flow, sy0, dsy0, sy);
    const int cold_calls = calls;
    for (const double guess : {expect, 1.05 * expect, 0.9 * expect}) {
      calls = 0;
      const double warm = mps::j2_plastic_increment(q, h, flow, sy0, dsy0, sy, guess);
      EXPECT_NEAR(warm, cold, 1e-12 * cold) << "alpha_n " << alpha_n << " guess " << guess;
      EXPECT_NEAR(q - h * warm - sy, 0.0, 1e-13 * q);
      EXPECT_LT(calls, cold_calls) << "alpha_n " << alpha_n << " guess " << guess;
    }
    EXPECT_NEAR(cold, expect, 1e-12 * expect);
    calls = 0;
    mps::j2_plastic_increment(q, h, flow, sy0, dsy0, sy, expect);
    EXPECT_LE(calls, 2);
  }
}
