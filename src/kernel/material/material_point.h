// The update of one material point: from its deformation gradient and committed plastic state
// to its stress, strain energy and trial plastic state, for the tensor formulation (neo-Hookean,
// or the finite-strain J2 return of the material's hardening law) and for a pairwise particle
// (the radial return of its bond extensions). The formulations' loops call these; nothing here
// knows about families or LAMMPS.
#pragma once

#include "kernel/material/hyperelastic.h"
#include "kernel/material/j2.h"
#include "kernel/material/material_law.h"
#include "kernel/material/pairwise_plasticity.h"
#include "kernel/material/plastic_state.h"

namespace mps {

struct MaterialPointResult {
  Mat<3> tau; // Kirchhoff stress
  double W;   // strain energy per unit reference volume
  bool ok;    // false: the point is inverted (det F <= 0)
};

// Material deformation gradient F -> Kirchhoff stress and strain energy density: neo-Hookean, or
// (PLASTIC) the J2 return from the committed state row to the trial row, its iteration started
// from guess (the last step's increment; 0: none), heating the trial state (volume: the point's,
// for its plastic work).
template <bool PLASTIC>
inline MaterialPointResult material_point(const MaterialLaw &law, const Mat<3> &F,
                                          const double *state, double *trial, double dt,
                                          double volume, double guess = 0.0)
{
  MaterialPointResult r{};
  if constexpr (!PLASTIC) {
    r.ok = neo_hookean<3>(F, law.elastic.bulk, law.elastic.mu, r.tau, r.W);
  } else {
    J2State js;
    js.cp_inv = plastic::load_cp_inv(state);
    js.alpha = state[plastic::alpha];
    js.guess = guess;
    J2Result j2;
    r.ok = law.with_flow(state, dt, [&](const auto &flow) {
      return j2_update(F, law.elastic.bulk, law.elastic.mu, flow, js, j2);
    });
    if (!r.ok) return r;
    r.tau = j2.tau;
    r.W = j2.energy;
    plastic::store_cp_inv(js.cp_inv, trial);
    trial[plastic::alpha] = js.alpha;
    law.heat(state, trial, j2.sigma_y, j2.dalpha, dt, volume);
  }
  return r;
}

// The radial return of a pairwise particle (pairwise_plasticity.h) with sum_w_ee =
// sum_j w_ij (e_ij - p_ij)^2 of its trial state; writes the trial state row.
inline PairwisePlasticResult particle_return(const MaterialLaw &law, double sum_w_ee, double n0,
                                             int d, const double *state, double *trial, double dt,
                                             double volume)
{
  const double mu = law.elastic.mu;
  const auto r = law.with_flow(
      state, dt, [&](const auto &flow) { return pairwise_return(sum_w_ee, n0, d, mu, flow); });
  trial[plastic::alpha] = state[plastic::alpha] + r.dalpha;
  law.heat(state, trial, r.sigma_y, r.dalpha, dt, volume);
  return r;
}

} // namespace mps
