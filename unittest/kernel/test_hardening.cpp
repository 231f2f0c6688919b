// Isotropic hardening laws of hardening.h: the tabulated stress-strain curve (points moved to
// plastic strain, piecewise linear, flat beyond the last point) and Johnson-Cook (values against
// hand-computed numbers, rate and temperature clipping, the alpha-derivative including the rate
// term against a central finite difference).
#include "lattice.h"

#include "kernel/material/hardening.h"
#include "kernel/material/material_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace mps_test;

namespace {

const double youngs = 124e9; // copper

// Copper-like multilinear curve (total strain, true stress); the first point is on the elastic
// line, so it is the yield point.
std::vector<mps::CurvePoint> copper_curve()
{
  return {{75e6 / youngs, 75e6}, {0.01, 120e6}, {0.05, 180e6}, {0.10, 220e6}, {0.20, 250e6}};
}

// Plastic strain of curve point k: total strain minus the elastic strain s_k / E.
double plastic_strain(const mps::CurvePoint &p)
{
  return p.strain - p.stress / youngs;
}

struct Flow {
  double sy, dsy;
};

Flow tabulated(const mps::CurveHardening &h, double a)
{
  Flow f{};
  h.eval(a, f.sy, f.dsy);
  return f;
}

// Johnson-Cook constants of OFHC copper (as in potentials/copper.mps):
// A B n C m rate0 = 90e6 292e6 0.31 0.025 1.09 1, T_ref = 298 K, T_melt = 1356 K.
mps::JohnsonCookHardening copper_jc()
{
  mps::JohnsonCookHardening h;
  h.p = {90e6, 292e6, 0.31, 0.025, 1.09, 1.0};
  h.T_ref = 298.0;
  h.T_melt = 1356.0;
  return h;
}

Flow jc(const mps::JohnsonCookHardening &h, double a, double rate, double T)
{
  // sigma_y(a) and its a-derivative at a constant rate and temperature
  Flow f{};
  const double fr = h.rate_factor(rate) * h.thermal(T);
  const double an = a > 0.0 ? std::pow(a, h.p.n) : 0.0;
  f.sy = (h.p.A + h.p.B * an) * fr;
  f.dsy = h.slope(a, an, fr);
  return f;
}

// sigma_y(a) at a constant rate and temperature
void set(const mps::JohnsonCookHardening &h, double a, double rate, double T, double &sy)
{
  sy = jc(h, a, rate, T).sy;
}

Flow jc_increment(const mps::JohnsonCookHardening &h, double alpha_n, double da, double dt,
                  double T)
{
  Flow f{};
  h.increment(alpha_n, dt, T)(da, f.sy, f.dsy);
  return f;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Tabulated curve

TEST(Hardening, TabulatedYieldsAtTheFirstPoint)
{
  const mps::CurveHardening h(copper_curve(), youngs);
  const Flow f = tabulated(h, 0.0);
  report("tabulated sigma_y(0)", f.sy);
  EXPECT_EQ(f.sy, 75e6);
  ASSERT_EQ(h.alpha.size(), copper_curve().size());
  EXPECT_EQ(h.alpha[0], 0.0) << "the first point is the yield point, at zero plastic strain";
}

TEST(Hardening, TabulatedPassesThroughEveryPointAtItsPlasticStrain)
{
  const auto curve = copper_curve();
  const mps::CurveHardening h(curve, youngs);
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const double a = k == 0 ? 0.0 : plastic_strain(curve[k]);
    EXPECT_NEAR(h.alpha[k], a, 1e-15) << "point " << k;
    const Flow f = tabulated(h, a);
    report("tabulated sigma_y at point " + std::to_string(k), f.sy);
    EXPECT_NEAR(f.sy, curve[k].stress, 1e-12 * curve[k].stress) << "point " << k;
  }
}

TEST(Hardening, TabulatedIsLinearBetweenPoints)
{
  const auto curve = copper_curve();
  const mps::CurveHardening h(curve, youngs);
  for (std::size_t k = 1; k < curve.size(); ++k) {
    const double a0 = k == 1 ? 0.0 : plastic_strain(curve[k - 1]);
    const double a1 = plastic_strain(curve[k]);
    const double slope = (curve[k].stress - curve[k - 1].stress) / (a1 - a0);
    for (double t : {0.01, 0.25, 0.5, 0.9, 0.99}) {
      const double a = a0 + t * (a1 - a0);
      const Flow f = tabulated(h, a);
      const double expected = curve[k - 1].stress + t * (curve[k].stress - curve[k - 1].stress);
      EXPECT_NEAR(f.sy, expected, 1e-12 * expected) << "segment " << k << " t " << t;
      EXPECT_NEAR(f.dsy, slope, 1e-10 * slope) << "segment " << k << " t " << t;
    }
    report("tabulated slope of segment " + std::to_string(k), slope);
  }
}

TEST(Hardening, TabulatedIsFlatBeyondTheLastPoint)
{
  const auto curve = copper_curve();
  const mps::CurveHardening h(curve, youngs);
  const double last = plastic_strain(curve.back());
  for (double a : {last, last + 1e-9, last + 0.1, 10.0}) {
    const Flow f = tabulated(h, a);
    EXPECT_EQ(f.sy, 250e6) << "alpha " << a;
    EXPECT_EQ(f.dsy, 0.0) << "alpha " << a;
  }
  // a single point is perfect plasticity
  const mps::CurveHardening perfect({{75e6 / youngs, 75e6}}, youngs);
  for (double a : {0.0, 0.01, 1.0}) {
    const Flow f = tabulated(perfect, a);
    EXPECT_EQ(f.sy, 75e6);
    EXPECT_EQ(f.dsy, 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Johnson-Cook

// Reference values computed independently (Python, double precision) from
// (A + B a^n) (1 + C ln(rate/rate0)) (1 - T*^m), T* = (T - 298) / (1356 - 298).
TEST(Hardening, JohnsonCookMatchesHandComputedValues)
{
  const auto h = copper_jc();
  struct Case {
    double a, rate, T, sy;
  };
  const Case cases[] = {
      {0.0, 1.0, 298.0, 90000000.0},           {0.1, 1.0, 298.0, 233015415.2555863},
      {0.05, 1e3, 298.0, 240827002.74987197},  {0.2, 1e4, 600.0, 244993615.92430338},
      {0.5, 50.0, 1000.0, 128846355.36970545},
  };
  for (const Case &c : cases) {
    const Flow f = jc(h, c.a, c.rate, c.T);
    EXPECT_NEAR(f.sy, c.sy, 1e-13 * c.sy) << "a " << c.a << " rate " << c.rate << " T " << c.T;
    // and against the formula written out here
    const double Ts = (c.T - h.T_ref) / (h.T_melt - h.T_ref);
    const double formula = (90e6 + 292e6 * std::pow(c.a, 0.31)) *
                           (1.0 + 0.025 * std::log(c.rate / 1.0)) * (1.0 - std::pow(Ts, 1.09));
    EXPECT_NEAR(f.sy, formula, 1e-13 * formula);
  }
  report("JC sigma_y(a=0.2, rate=1e4, T=600)", jc(h, 0.2, 1e4, 600.0).sy);
}

TEST(Hardening, JohnsonCookRateBelowReferenceGivesFactorOne)
{
  const auto h = copper_jc();
  for (double a : {0.0, 0.05, 0.3}) {
    const Flow ref = jc(h, a, 1.0, 298.0);
    for (double rate : {0.0, 1e-6, 0.01, 0.5, 1.0}) {
      const Flow f = jc(h, a, rate, 298.0);
      EXPECT_EQ(f.sy, ref.sy) << "a " << a << " rate " << rate;
      EXPECT_EQ(f.dsy, ref.dsy) << "a " << a << " rate " << rate;
    }
    EXPECT_EQ(ref.sy, 90e6 + 292e6 * std::pow(a, 0.31));
  }
  EXPECT_EQ(h.rate_factor(0.3), 1.0);
  EXPECT_NEAR(h.rate_factor(100.0), 1.0 + 0.025 * std::log(100.0), 1e-15);
  // hand value: a = 0.3, rate 0.01 < rate0
  EXPECT_NEAR(jc(h, 0.3, 0.01, 298.0).sy, 291043687.04547006, 1e-13 * 291043687.04547006);
}

TEST(Hardening, JohnsonCookTemperatureClipping)
{
  const auto h = copper_jc();
  for (double T : {1356.0, 1400.0, 5000.0}) {
    const Flow f = jc(h, 0.1, 1e3, T);
    EXPECT_EQ(f.sy, 0.0) << "T " << T << " at or above T_melt";
    EXPECT_EQ(f.dsy, 0.0) << "T " << T;
  }
  // below the reference temperature there is no thermal softening (T* clipped to 0)
  for (double T : {100.0, 298.0})
    EXPECT_EQ(jc(h, 0.1, 1.0, T).sy, jc(h, 0.1, 1.0, 298.0).sy) << "T " << T;
  // no melting temperature: no thermal term at all
  mps::JohnsonCookHardening cold = h;
  cold.T_melt = 0.0;
  EXPECT_EQ(jc(cold, 0.1, 1.0, 2000.0).sy, jc(h, 0.1, 1.0, 298.0).sy);
}

// d sigma_y / d da of increment(), with the rate da / dt above and below rate0, against a
// central difference (step 1e-5 da: truncation ~1e-10, round-off ~1e-10 relative).
TEST(Hardening, JohnsonCookIncrementDerivativeMatchesFiniteDifference)
{
  const auto h = copper_jc();
  struct Case {
    double alpha_n, da, dt, T;
  };
  const Case cases[] = {
      {0.0, 1e-3, 1e-6, 298.0},  // rate 1e3
      {0.05, 2e-4, 1e-7, 298.0}, // rate 2e3
      {0.2, 5e-3, 1e-6, 700.0},  // rate 5e3, hot
      {0.1, 1e-5, 1e-8, 400.0},  // rate 1e3, tiny increment
      {0.1, 1e-4, 1.0, 298.0},   // rate 1e-4 < rate0: no rate term
      {0.3, 1e-3, 0.0, 500.0},   // dt = 0: rate taken as 0
  };
  double worst = 0.0;
  for (const Case &c : cases) {
    const double h_fd = 1e-5 * c.da;
    const Flow f = jc_increment(h, c.alpha_n, c.da, c.dt, c.T);
    const Flow p = jc_increment(h, c.alpha_n, c.da + h_fd, c.dt, c.T);
    const Flow m = jc_increment(h, c.alpha_n, c.da - h_fd, c.dt, c.T);
    const double fd = (p.sy - m.sy) / (2.0 * h_fd);
    const double rel = std::fabs(f.dsy - fd) / std::fabs(fd);
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-6) << "alpha_n " << c.alpha_n << " da " << c.da << " dt " << c.dt
                         << ": analytic " << f.dsy << " finite difference " << fd;
    // the value is eval() at alpha_n + da and rate da / dt
    const double rate = c.dt > 0.0 ? c.da / c.dt : 0.0;
    EXPECT_EQ(f.sy, jc(h, c.alpha_n + c.da, rate, c.T).sy);
  }
  report("JC increment derivative worst relative error", worst);
}

// The adiabatic tangent is d sigma/d alpha + d sigma/dT beta sigma / (rho c_p): checked against
// central differences of the flow stress at a state on either side of the instability.
TEST(AdiabaticTangent, MatchesFiniteDifferencesOfTheFlowStress)
{
  const auto h = copper_jc();
  const double beta = 0.9, rho_cp = 8960 * 383.0, rate = 1e7;
  for (double a : {0.3, 2.0}) {
    for (double T : {400.0, 900.0}) {
      const double ea = 1e-6 * a, eT = 1e-3;
      double sp, sm;
      set(h, a + ea, rate, T, sp);
      set(h, a - ea, rate, T, sm);
      const double dsda = (sp - sm) / (2 * ea);
      set(h, a, rate, T + eT, sp);
      set(h, a, rate, T - eT, sm);
      const double dsdT = (sp - sm) / (2 * eT);
      double s;
      set(h, a, rate, T, s);
      const double expect = dsda + dsdT * beta * s / rho_cp;
      EXPECT_NEAR(h.adiabatic_tangent(a, rate, T, beta, rho_cp), expect, 1e-5 * std::fabs(dsda))
          << "alpha " << a << " T " << T;
    }
  }
}

// Along an adiabatic path at a constant rate the tangent falls through zero once: for copper at
// 1e8 1/s near plastic strain 1.67 and 504 K (the same integration, doc/materials.md). Molten
// material has no tangent left.
TEST(AdiabaticTangent, CopperLosesStabilityOnceAlongAnAdiabaticPath)
{
  const auto h = copper_jc();
  const double beta = 0.9, rho_cp = 8960 * 383.0, rate = 1e8, da = 1e-4;
  double a = 0.0, T = 298.0, onset = -1.0, T_onset = 0.0;
  int crossings = 0;
  bool stable = true;
  while (a < 4.0) {
    const bool now = h.adiabatic_tangent(a, rate, T, beta, rho_cp) > 0.0;
    if (now != stable) {
      crossings++;
      onset = a;
      T_onset = T;
    }
    stable = now;
    double s;
    set(h, a, rate, T, s);
    T += beta * s * da / rho_cp;
    a += da;
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_NEAR(onset, 1.67, 0.01);
  EXPECT_NEAR(T_onset, 504.0, 2.0);
  EXPECT_EQ(h.adiabatic_tangent(1.0, rate, 1400.0, beta, rho_cp), 0.0);
}
