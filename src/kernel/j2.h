// Finite-strain J2 plasticity with isotropic hardening: multiplicative split, neo-Hookean
// elasticity in Simo's decoupled form (as in hyperelastic.h) and radial return on the
// deviatoric Kirchhoff stress (Simo 1988; Simo & Hughes 1998, box 9.1). The state is the
// inverse plastic right Cauchy-Green tensor Cp^-1 (so the trial elastic left Cauchy-Green
// tensor is be = F Cp^-1 F^T, with no need for the previous F), the equivalent plastic strain
// alpha and the temperature. Plastic flow is isochoric: det Cp^-1 stays 1.
#pragma once

#include "small_matrix.h"

#include <cmath>

namespace mps {

struct J2State {
  Mat<3> cp_inv = Mat<3>::identity();
  double alpha = 0.0;
};

struct J2Result {
  Mat<3> tau;      // Kirchhoff stress
  double energy;   // elastic strain energy per unit reference volume
  double dalpha;   // increment of equivalent plastic strain
  double sigma_y;  // flow stress at the end of the step (0 if elastic)
};

// Solve q_trial - 3 mubar dalpha - sigma_y(dalpha) = 0 for dalpha >= 0 by Newton's method,
// safeguarded by bisection (the residual decreases monotonically for hardening laws).
template <class Flow>
inline double j2_plastic_increment(double q_trial, double mubar, const Flow &flow, double &sy)
{
  double lo = 0.0, hi = q_trial / (3.0 * mubar);
  double dsy;
  flow(0.0, sy, dsy);
  double da = (q_trial - sy) / (3.0 * mubar + dsy);
  if (!(da > lo && da < hi)) da = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    flow(da, sy, dsy);
    const double g = q_trial - 3.0 * mubar * da - sy;
    if (g > 0.0)
      lo = da;
    else
      hi = da;
    if (std::fabs(g) <= 1e-14 * q_trial) break;
    double next = da + g / (3.0 * mubar + dsy);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == da) break;
    da = next;
  }
  flow(da, sy, dsy);
  return da;
}

// One step. flow(dalpha, sigma_y, dsigma_y/ddalpha) gives the flow stress at alpha_n + dalpha
// (its rate and temperature dependence are the caller's). Returns false if det F <= 0.
template <class Flow>
inline bool j2_update(const Mat<3> &F, double bulk, double mu, const Flow &flow, J2State &state,
                      J2Result &out)
{
  const double J = determinant(F);
  if (!(J > 0.0)) return false;
  const Mat<3> be = F * state.cp_inv * transpose(F);
  const double scale = std::pow(J, -2.0 / 3.0);
  Mat<3> bbar = scale * be;
  const double Ie = trace(bbar) / 3.0;
  Mat<3> s = mu * bbar;
  for (int i = 0; i < 3; ++i) s.a[i][i] -= mu * Ie;
  const double snorm = std::sqrt(contract(s, s));
  const double q_trial = std::sqrt(1.5) * snorm;

  double sy0, dsy0;
  flow(0.0, sy0, dsy0);
  out.dalpha = 0.0;
  out.sigma_y = 0.0;
  if (q_trial > sy0 && snorm > 0.0) {
    const double mubar = mu * Ie;
    double sy;
    const double da = j2_plastic_increment(q_trial, mubar, flow, sy);
    // radial return: s = s_trial (1 - 3 mubar da / q_trial)
    const double shrink = 1.0 - 3.0 * mubar * da / q_trial;
    s = shrink * s;
    // bbar_e = s / mu + x I with x chosen so that det(bbar_e) = 1 (isochoric flow, Simo &
    // Hughes 9.3.2): with A = s / mu traceless, det(A + x I) = x^3 - tr(A^2)/2 x + det A.
    const Mat<3> A = (1.0 / mu) * s;
    const double i2 = 0.5 * contract(A, A), detA = determinant(A);
    double x = Ie;
    for (int it = 0; it < 20; ++it) {
      const double g = x * x * x - i2 * x + detA - 1.0;
      const double step = g / (3.0 * x * x - i2);
      x -= step;
      if (std::fabs(step) <= 1e-15 * x) break;
    }
    bbar = A;
    for (int i = 0; i < 3; ++i) bbar.a[i][i] += x;
    Mat<3> Finv;
    if (!invert(F, Finv)) return false;
    state.cp_inv = (1.0 / scale) * (Finv * bbar * transpose(Finv));
    state.alpha += da;
    out.dalpha = da;
    out.sigma_y = sy;
  }
  const double p = 0.5 * bulk * (J * J - 1.0);
  out.tau = s;
  for (int i = 0; i < 3; ++i) out.tau.a[i][i] += p;
  out.energy =
      0.5 * bulk * (0.5 * (J * J - 1.0) - std::log(J)) + 0.5 * mu * (trace(bbar) - 3.0);
  return true;
}

} // namespace mps
