// The pairwise formulation (the paper's model): central pair forces from the normal pair strain
// eps_ij = (|x_ij| - |X_ij|) / |X_ij| and a volumetric strain from the MPS divergence with the
// consistent factor d/n0 (the paper prints 2d/n0, the Laplacian's coefficient):
//   theta_i = (d / n0_i) sum_j w_ij eps_ij,
//   W_i = K/2 theta_i^2 + mu (d+2)/2 (d/n0_i) sum_j w_ij (eps_ij - theta_i/d)^2.
// The second term is the shear response: the deviatoric part of each pair's stretch. On a
// neighbourhood with isotropic second and fourth moments it gives exactly
// W = K/2 tr(eps)^2 + mu dev(eps):dev(eps), so every 0 <= nu < 0.5 is reachable, and both terms
// are positive. Since sum_j w_ij (eps_ij - theta_i/d) = 0, dW_i/d eps_ij is local:
//   t_ij = (d w_ij / n0_i) [ K theta_i + mu (d+2) (eps_ij - theta_i/d) ],
// and the force on i is (V_i t_ij + V_j t_ji) e_ij / |X_ij| along the current pair direction.
#pragma once

namespace mps {

struct PairwiseParticle {
  double theta; // volumetric strain
  double c_vol; // V_i d / n0_i * (K theta_i - mu (d+2) (theta_i / d + S_i / n0_i))
  double c_dev; // V_i d / n0_i * mu (d+2)
};

// S = sum_j w_ij (e_ij - p_ij) is zero in elasticity; with bond plastic extensions p_ij that do
// not sum to zero it keeps the force the exact gradient of the energy (pairwise_plasticity.h).
inline PairwiseParticle pairwise_coefficients(double theta, double n0, double volume, double bulk,
                                              double mu, int d, double sum_w_elastic = 0.0)
{
  PairwiseParticle p;
  p.theta = theta;
  const double s = volume * d / n0;
  p.c_vol = s * ((bulk - mu * (d + 2) / d) * theta - mu * (d + 2) * sum_w_elastic / n0);
  p.c_dev = s * mu * (d + 2);
  return p;
}

// Scalar dE/d eps_ij from both ends of the pair (divide by |X_ij| and multiply by e_ij for the
// force on i); eps is the elastic part of the pair strain (eps_ij - p_ij with plasticity).
inline double pairwise_pair_tension(const PairwiseParticle &pi, const PairwiseParticle &pj,
                                    double w, double eps)
{
  return w * (pi.c_vol + pj.c_vol + (pi.c_dev + pj.c_dev) * eps);
}

// Elastic energy of one particle given sum_j w_ij eps_ij^2.
inline double pairwise_energy(double theta, double n0, double volume, double bulk, double mu, int d,
                              double sum_w_eps2)
{
  // (d/n0) sum w (eps - theta/d)^2 = (d/n0) sum w eps^2 - theta^2/d
  const double dev = d / n0 * sum_w_eps2 - theta * theta / d;
  return volume * (0.5 * bulk * theta * theta + 0.5 * mu * (d + 2) * dev);
}

} // namespace mps
