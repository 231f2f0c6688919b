// Plasticity of the pairwise formulation: the paper's stress-strain curve acts on the
// deviatoric pair extensions e_ij = eps_ij - theta_i / d of a particle as a whole, with elastic
// unloading. Each pair carries a plastic extension p_ij; the elastic part e_ij - p_ij gives the
// deviatoric energy of pairwise.h. On a neighbourhood with isotropic moments,
//   |dev eps_e|^2 = (d+2)/2 (d/n0) sum_j w_ij (e_ij - p_ij)^2,
// and the equivalent stress q = c_d 2 mu |dev eps_e| with c_d = sqrt(d/(d-1)) is the uniaxial
// stress in d dimensions (von Mises in 3D). Yield q <= sigma_y(alpha); the return is radial in
// pair-extension space, p_ij += delta (e_ij - p_ij), so sum_j w_ij p_ij stays zero and the pair
// forces stay local. The scalar equation is that of J2 with h = 2 d / (d-1) mu.
#pragma once

#include "kernel/material/j2.h"

#include <cmath>
#include <cstddef>

namespace mps {

struct PairwisePlasticResult {
  double delta;   // fraction of the trial elastic extensions turned plastic
  double dalpha;  // increment of equivalent plastic strain
  double sigma_y; // flow stress at the end of the step (0 if elastic)
};

// sum_w_ee = sum_j w_ij (e_ij - p_ij)^2 of the trial state.
template <class Flow>
inline PairwisePlasticResult pairwise_return(double sum_w_ee, double n0, int d, double mu,
                                             const Flow &flow)
{
  PairwisePlasticResult r{0.0, 0.0, 0.0};
  const double dev = std::sqrt(std::fmax(0.0, 0.5 * (d + 2) * d / n0 * sum_w_ee));
  const double cd = std::sqrt(double(d) / (d - 1));
  const double q_trial = cd * 2.0 * mu * dev;
  double sy0, dsy0;
  flow(0.0, sy0, dsy0);
  if (!(q_trial > sy0)) return r;
  const double h = 2.0 * d / (d - 1) * mu;
  double sy;
  r.dalpha = j2_plastic_increment(q_trial, h, flow, sy0, dsy0, sy);
  r.delta = h * r.dalpha / q_trial;
  r.sigma_y = sy;
  return r;
}

} // namespace mps
