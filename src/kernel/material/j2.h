// Finite-strain J2 plasticity with isotropic hardening: multiplicative split, Hencky
// (logarithmic) elasticity and the exponential-map radial return in principal logarithmic
// stretches (Simo 1992, CMAME 99:61; Simo & Hughes 1998, ch. 9). In principal log strains the
// return is the small-strain one, so it is exact for proportional loading whatever the step size.
// The state is the inverse plastic right Cauchy-Green tensor Cp^-1 (the trial elastic left
// Cauchy-Green tensor is be = F Cp^-1 F^T, so the previous F is not needed), the equivalent
// plastic strain alpha and the temperature. Plastic flow is isochoric: det Cp^-1 stays 1.
//   W = K/2 (ln J)^2 + mu |dev eps_e|^2,   tau = K ln J I + 2 mu dev eps_e,  eps_e = ln V_e.
// The return is radial, so it needs no principal axes: while be is within 10 % of the identity
// (always, for metals away from shocks) ln be and the updated be = exp(2 eps_e) come from
// series (matrix_functions.h); otherwise from the eigen-decomposition of be. Both give the same
// result to round-off.
#pragma once

#include "kernel/math/matrix_functions.h"
#include "kernel/math/small_matrix.h"
#include "kernel/math/symmetric_eigen.h"

#include <cmath>

namespace mps {

struct J2State {
  Mat<3> cp_inv = Mat<3>::identity();
  double alpha = 0.0;
  // where the return's Newton iteration starts: the particle's increment of the last step (the
  // rate changes little from step to step); 0: from the elastic predictor
  double guess = 0.0;
};

struct J2Result {
  Mat<3> tau;     // Kirchhoff stress
  double energy;  // elastic strain energy per unit reference volume
  double dalpha;  // increment of equivalent plastic strain
  double sigma_y; // flow stress at the end of the step (0 if elastic)
};

// Solve q_trial - h dalpha - sigma_y(dalpha) = 0 for dalpha >= 0 by Newton's method,
// safeguarded by bisection (the residual decreases monotonically for hardening laws). h is the
// elastic stiffness of the equivalent stress against plastic strain: 3 mu for J2 in 3D. sy0 and
// dsy0: flow(0), which the caller evaluated to decide that the step yields; sy: the flow
// stress at the returned increment.
template <class Flow>
inline double j2_plastic_increment(double q_trial, double h, const Flow &flow, double sy0,
                                   double dsy0, double &sy, double guess = 0.0)
{
  double lo = 0.0, hi = q_trial / h;
  double dsy;
  double da = guess > 0.0 && guess < hi ? guess : (q_trial - sy0) / (h + dsy0);
  if (!(da > lo && da < hi)) da = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    flow(da, sy, dsy);
    const double g = q_trial - h * da - sy;
    if (g > 0.0)
      lo = da;
    else
      hi = da;
    if (std::fabs(g) <= 1e-14 * q_trial) return da;
    double next = da + g / (h + dsy);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == da) return da;
    da = next;
  }
  flow(da, sy, dsy);
  return da;
}

// The scalar part of the radial return, shared by both routes: whether the step is plastic, and
// then out.dalpha, out.sigma_y and the factor that scales the trial deviatoric stress back onto
// the yield surface.
template <class Flow>
inline bool j2_radial_return(double q_trial, double mu, const Flow &flow, J2Result &out,
                             double &shrink, double guess = 0.0)
{
  double sy0, dsy0;
  flow(0.0, sy0, dsy0);
  out.dalpha = 0.0;
  out.sigma_y = 0.0;
  shrink = 1.0;
  if (!(q_trial > sy0)) return false;
  out.dalpha = j2_plastic_increment(q_trial, 3.0 * mu, flow, sy0, dsy0, out.sigma_y, guess);
  shrink = 1.0 - 3.0 * mu * out.dalpha / q_trial;
  return true;
}

// The return in tensor form from the trial logarithmic strain eps = ln(be)/2: the same
// arithmetic as the principal-stretch version below, on the whole (symmetric) tensor.
template <class Flow>
inline bool j2_return_series(const Mat<3> &F, const Sym &eps, double bulk, double mu,
                             const Flow &flow, J2State &state, J2Result &out)
{
  const double lnJ = eps.s[0] + eps.s[1] + eps.s[2];
  Sym dev;
  for (int k = 0; k < 6; ++k) dev.s[k] = 2.0 * mu * eps.s[k];
  for (int a = 0; a < 3; ++a) dev.s[a] -= 2.0 * mu * lnJ / 3.0;
  const double q_trial = std::sqrt(1.5 * sym_norm2(dev));

  double shrink;
  if (j2_radial_return(q_trial, mu, flow, out, shrink, state.guess)) {
    for (double &e : dev.s) e *= shrink;
    // be = exp(2 eps) = exp(2 lnJ / 3) exp(dev / mu)
    Sym M, E;
    for (int k = 0; k < 6; ++k) M.s[k] = dev.s[k] / mu;
    Mat<3> Finv;
    if (!exp_near_zero(M, E) || !invert(F, Finv)) return false;
    state.cp_inv = std::exp(2.0 * lnJ / 3.0) * (Finv * mat_of(E) * transpose(Finv));
    state.cp_inv = std::cbrt(1.0 / determinant(state.cp_inv)) * state.cp_inv;
    state.alpha += out.dalpha;
  }
  Sym tau = dev;
  for (int a = 0; a < 3; ++a) tau.s[a] += bulk * lnJ;
  out.tau = mat_of(tau);
  out.energy = 0.5 * bulk * lnJ * lnJ + sym_norm2(dev) / (4.0 * mu);
  return true;
}

// The return in principal logarithmic stretches, from the eigen-decomposition of be.
template <class Flow>
inline bool j2_return_spectral(const Mat<3> &F, const Mat<3> &be, double bulk, double mu,
                               const Flow &flow, J2State &state, J2Result &out)
{
  double lam2[3];
  Mat<3> V;
  symmetric_eigen(be, lam2, V);
  double eps[3];
  for (int a = 0; a < 3; ++a) {
    if (!(lam2[a] > 0.0)) return false;
    eps[a] = 0.5 * std::log(lam2[a]);
  }
  const double lnJ = eps[0] + eps[1] + eps[2];
  double dev[3];
  for (int a = 0; a < 3; ++a) dev[a] = 2.0 * mu * (eps[a] - lnJ / 3.0);
  const double q_trial = std::sqrt(1.5 * (dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2]));

  double shrink;
  if (j2_radial_return(q_trial, mu, flow, out, shrink, state.guess)) {
    for (int a = 0; a < 3; ++a) {
      dev[a] *= shrink;
      eps[a] = lnJ / 3.0 + dev[a] / (2.0 * mu);
    }
    double b[3];
    for (int a = 0; a < 3; ++a) b[a] = std::exp(2.0 * eps[a]);
    Mat<3> Finv;
    if (!invert(F, Finv)) return false;
    state.cp_inv = Finv * spectral_compose(V, b) * transpose(Finv);
    // det Cp^-1 = 1 holds in exact arithmetic; remove the round-off the log/exp pair adds
    state.cp_inv = std::cbrt(1.0 / determinant(state.cp_inv)) * state.cp_inv;
    state.alpha += out.dalpha;
  }
  double t[3];
  for (int a = 0; a < 3; ++a) t[a] = bulk * lnJ + dev[a];
  out.tau = spectral_compose(V, t);
  out.energy =
      0.5 * bulk * lnJ * lnJ + (dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2]) / (4.0 * mu);
  return true;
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
  Sym eps;
  if (log_near_identity(sym_of(be), eps)) {
    for (double &e : eps.s) e *= 0.5;
    J2State trial = state;
    if (j2_return_series(F, eps, bulk, mu, flow, trial, out)) {
      state = trial;
      return true;
    }
  }
  return j2_return_spectral(F, be, bulk, mu, flow, state, out);
}

} // namespace mps
