// Heat conduction between MPS particles. Pure kernel: no LAMMPS dependency.
//
// The MPS Laplacian of a particle i in d dimensions (Koshizuka & Oka 1996),
//   lap T_i = (2 d / (lambda n0)) sum_j (T_j - T_i) w_ij,
// with n0 the weight sum and lambda = sum w r^2 / sum w of an interior particle: exact for
// quadratic fields inside a square or cubic lattice. The weight is the cubic one, finite at r = 0,
// so particles squeezed together in a jet exchange heat at a bounded rate (the 1/r^2 form or the
// singular weight re/r - 1 would make the explicit step vanish there). Written as exchanges
// between pairs, C_i dT_i/dt = sum_j G_ij (T_j - T_i) with heat capacity C_i = rho c_p V_i and
// conductance G_ij = k 2 d V w_ij / (lambda n0). G_ij is symmetric, so whatever i loses j gains:
// the heat exchanged sums to zero to round-off.
#pragma once

#include "kernel/discretisation/weight.h"

#include <cmath>

namespace mps {

// the weight of the conduction stencil
inline double conduction_weight(double r, double re)
{
  return weight<WeightKind::cubic>(r, re);
}

// the conductance of a pair with weight w, conductivity k, particle volume V (per unit thickness
// in 2D), and the interior particle's weight sum n0 and lambda
inline double conductance(double k, double w, double volume, double n0, double lambda, int dim)
{
  return n0 > 0.0 && lambda > 0.0 ? k * 2.0 * dim * volume * w / (lambda * n0) : 0.0;
}

// conductivity of a bonded interface between materials of conductivities ki and kj: two
// half-spacings in series (the harmonic mean)
inline double series_conductivity(double ki, double kj)
{
  return ki + kj > 0.0 ? 2.0 * ki * kj / (ki + kj) : 0.0;
}

// A contact conductance h (W/(m^2 K)) across an interface of particles a spacing l apart acts
// like a layer of conductivity h l: a jump dT over one spacing then carries the flux h dT.
inline double contact_conductivity(double h, double spacing)
{
  return h * spacing;
}

// Explicit sub-steps with dt_sub sum_j G_ij / C_i <= 1/2 for every particle: the update's
// eigenvalues (within [-2 max_rate, 0] by Gershgorin) then give factors in [0, 1], so no mode
// grows or changes sign (at 1, two particles would swap their temperatures every sub-step).
inline int conduction_substeps(double dt, double max_rate)
{
  const double n = std::ceil(2.0 * dt * max_rate);
  return n > 1.0 ? static_cast<int>(std::fmin(n, 1e9)) : 1;
}

} // namespace mps
